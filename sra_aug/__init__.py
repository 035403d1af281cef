"""sra: systematic fault augmentation of multi-physical system models."""

__version__ = "0.1.0"
