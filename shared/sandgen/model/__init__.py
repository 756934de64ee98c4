"""The latent diffusion model: point-cloud autoencoder, improved DDPM, denoisers, samplers."""
