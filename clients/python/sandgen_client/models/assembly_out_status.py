from enum import StrEnum

class AssemblyOutStatus(StrEnum):
    CANCELLED = "cancelled"
    DONE = "done"
    FAILED = "failed"
    QUEUED = "queued"
    RUNNING = "running"
    WAITING_FOR_GRAINS = "waiting_for_grains"

    def __str__(self) -> str:
        return str(self.value)
