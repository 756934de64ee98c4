from enum import StrEnum

class AssemblyRequestFormat(StrEnum):
    PLY = "ply"
    STL = "stl"

    def __str__(self) -> str:
        return str(self.value)
