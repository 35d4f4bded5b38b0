"""The robots between the law and the bodies: actuation stage, robot models, plant, limits.

`actuation`: the stage the loop calls (point and differential-drive robots: what eq. 3 acts
on, what is held between control ticks, what pushes the bodies each step); `diffdrive`: the
diff-drive model (feedback linearisation, motor curve, traction) as numpy, the reference;
`diffdrive_kernels`: its compiled twin and the speed governor's; `twins`: the one place a
run picks reference or twin; `plant`: the wheels that turn commands into the bodies'
wrench every step; `limits`: actuator noise, gain error, sensing delay, the speed governor.
Pure: imports numpy, numba, `errors`, `schema`, `laws`, the engine's Protocol
(`engine.protocol`, never pymunk) and the run's `TickState`.
"""
