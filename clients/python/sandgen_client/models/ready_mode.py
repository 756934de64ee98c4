from enum import StrEnum

class ReadyMode(StrEnum):
    EMBEDDED = "embedded"
    SERVICE = "service"

    def __str__(self) -> str:
        return str(self.value)
