from enum import StrEnum

class GenerateRequestSamplerType0(StrEnum):
    ANCESTRAL = "ancestral"
    DDIM = "ddim"
    RESPACED = "respaced"

    def __str__(self) -> str:
        return str(self.value)
