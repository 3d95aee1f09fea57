"""floorbot: vision-based autonomous floor cleaning after Fleer (2018)."""

__version__ = "0.1.0"
