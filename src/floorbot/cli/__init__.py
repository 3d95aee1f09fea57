"""The ``floorbot`` command line."""
