"""Write heart-mask.png, the mask of image-mask.yaml: a dark heart on white, 96 × 96 px.

    python scenarios/shapes/make_mask.py

The heart is the region (x² + y² − 1)³ − x² y³ <= 0, anti-aliased by 4 × 4 supersampling;
8-bit grey PNG (a few kB).
"""

from pathlib import Path

import imageio.v3 as iio
import numpy as np

SIZE = 96
SUPER = 4


def main() -> None:
    """Draw the mask and write it beside this script."""
    n = SIZE * SUPER
    t = (np.arange(n) + 0.5) / n
    x, y = np.meshgrid(2.8 * t - 1.4, 1.35 - 2.8 * t)  # row 0 at the top
    inside = (x**2 + y**2 - 1.0) ** 3 - x**2 * y**3 <= 0.0
    cover = inside.reshape(SIZE, SUPER, SIZE, SUPER).mean(axis=(1, 3))
    grey = np.round(255 * (1.0 - cover)).astype(np.uint8)
    out = Path(__file__).with_name("heart-mask.png")
    iio.imwrite(out, grey)
    print(out, out.stat().st_size, "bytes")


if __name__ == "__main__":
    main()
