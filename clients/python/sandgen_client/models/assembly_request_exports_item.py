from enum import StrEnum

class AssemblyRequestExportsItem(StrEnum):
    LAMMPS = "lammps"
    LIGGGHTS = "liggghts"
    SPHERES = "spheres"
    YADE = "yade"

    def __str__(self) -> str:
        return str(self.value)
