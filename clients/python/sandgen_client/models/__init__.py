""" Contains all the data models used in inputs/outputs """

from .assembly_out import AssemblyOut
from .assembly_out_metrics_type_0 import AssemblyOutMetricsType0
from .assembly_out_params import AssemblyOutParams
from .assembly_out_status import AssemblyOutStatus
from .assembly_request import AssemblyRequest
from .assembly_request_exports_item import AssemblyRequestExportsItem
from .assembly_request_format import AssemblyRequestFormat
from .assembly_request_source import AssemblyRequestSource
from .batch_counts import BatchCounts
from .c2_st_figure import C2StFigure
from .container_spec import ContainerSpec
from .descriptor_stats import DescriptorStats
from .generate_request import GenerateRequest
from .generate_request_backend_type_0 import GenerateRequestBackendType0
from .generate_request_sampler_type_0 import GenerateRequestSamplerType0
from .get_grain_mesh_format import GetGrainMeshFormat
from .grain_out import GrainOut
from .grain_page import GrainPage
from .headline import Headline
from .health import Health
from .http_validation_error import HTTPValidationError
from .job_out import JobOut
from .job_out_params import JobOutParams
from .job_out_status import JobOutStatus
from .ks_figure import KsFigure
from .list_grains_format import ListGrainsFormat
from .list_grains_order import ListGrainsOrder
from .message import Message
from .model_detail import ModelDetail
from .model_detail_card import ModelDetailCard
from .model_detail_plots import ModelDetailPlots
from .model_detail_report_type_0 import ModelDetailReportType0
from .model_list import ModelList
from .model_summary import ModelSummary
from .ready import Ready
from .ready_checks import ReadyChecks
from .ready_mode import ReadyMode
from .ready_status import ReadyStatus
from .seed_result import SeedResult
from .shape_range import ShapeRange
from .shape_stats import ShapeStats
from .size_range import SizeRange
from .size_stats import SizeStats
from .stats_bounds import StatsBounds
from .stats_bounds_shape import StatsBoundsShape
from .stats_bounds_size import StatsBoundsSize
from .stats_out import StatsOut
from .stats_out_method import StatsOutMethod
from .validation_error import ValidationError
from .validation_error_context import ValidationErrorContext

__all__ = (
    "AssemblyOut",
    "AssemblyOutMetricsType0",
    "AssemblyOutParams",
    "AssemblyOutStatus",
    "AssemblyRequest",
    "AssemblyRequestExportsItem",
    "AssemblyRequestFormat",
    "AssemblyRequestSource",
    "BatchCounts",
    "C2StFigure",
    "ContainerSpec",
    "DescriptorStats",
    "GenerateRequest",
    "GenerateRequestBackendType0",
    "GenerateRequestSamplerType0",
    "GetGrainMeshFormat",
    "GrainOut",
    "GrainPage",
    "Headline",
    "Health",
    "HTTPValidationError",
    "JobOut",
    "JobOutParams",
    "JobOutStatus",
    "KsFigure",
    "ListGrainsFormat",
    "ListGrainsOrder",
    "Message",
    "ModelDetail",
    "ModelDetailCard",
    "ModelDetailPlots",
    "ModelDetailReportType0",
    "ModelList",
    "ModelSummary",
    "Ready",
    "ReadyChecks",
    "ReadyMode",
    "ReadyStatus",
    "SeedResult",
    "ShapeRange",
    "ShapeStats",
    "SizeRange",
    "SizeStats",
    "StatsBounds",
    "StatsBoundsShape",
    "StatsBoundsSize",
    "StatsOut",
    "StatsOutMethod",
    "ValidationError",
    "ValidationErrorContext",
)
