"""sandgen: realistic 3D sand grains and granular assemblies by latent diffusion."""

__version__ = "0.1.0"
