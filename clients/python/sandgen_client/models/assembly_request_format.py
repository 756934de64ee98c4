from enum import StrEnum

class AssemblyRequestFormat(StrEnum):
    OBJ = "obj"
    PLY = "ply"
    STL = "stl"

    def __str__(self) -> str:
        return str(self.value)
