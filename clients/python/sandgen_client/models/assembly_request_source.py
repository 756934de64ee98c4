from enum import StrEnum

class AssemblyRequestSource(StrEnum):
    CATALOG = "catalog"
    REFERENCE = "reference"

    def __str__(self) -> str:
        return str(self.value)
