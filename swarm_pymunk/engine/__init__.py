"""The pymunk adapter, the only part that imports pymunk.

Bodies, obstacles, arena walls, batch reads of poses and writes of forces, stepping,
contacts. May import `errors`, `schema` and `shapes`' geometry; nothing of the laws,
robots or runs.
"""
