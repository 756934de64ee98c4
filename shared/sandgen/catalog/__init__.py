"""The grain catalog: SQLAlchemy models, engines and migrations, mesh storage, queries."""

from sandgen.catalog.models import ApiKey, Assembly, Base, Grain, Job, JobBatch

__all__ = ["ApiKey", "Assembly", "Base", "Grain", "Job", "JobBatch"]
