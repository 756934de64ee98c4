from enum import StrEnum

class StatsOutMethod(StrEnum):
    EXACT = "exact"
    SAMPLED = "sampled"

    def __str__(self) -> str:
        return str(self.value)
