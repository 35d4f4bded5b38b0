"""The robots between the law and the bodies: drive stage, plant, limits.

The drive stage (point and differential-drive models), the diff-drive plant (feedback
linearisation, motor curve, traction) and the limits (actuator noise, gain error, sensing
delay, the speed governor). Pure: imports numpy, numba, `errors`, `schema` and `laws`.
"""
