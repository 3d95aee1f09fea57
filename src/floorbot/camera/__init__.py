"""The robot's eye: camera models, calibration, tilt statics, image unfolding, exposure."""
