"""Training entry points (autoencoder, diffusion) and ONNX export of the model directory."""
