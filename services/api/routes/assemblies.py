"""HTTP routes of granular assemblies: POST /assemblies, GET /assemblies/{id}, GET /assemblies/{id}/bundle."""

from fastapi import APIRouter

router = APIRouter()
