"""Perception: Algorithm 1 (target detection) and the image-to-world transforms."""
