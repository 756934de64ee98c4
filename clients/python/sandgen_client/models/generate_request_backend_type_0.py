from enum import StrEnum

class GenerateRequestBackendType0(StrEnum):
    ONNX = "onnx"
    TORCH = "torch"

    def __str__(self) -> str:
        return str(self.value)
