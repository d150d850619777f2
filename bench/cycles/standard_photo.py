# Writes the standard scene's photo and mask (bench/bench_scene.hpp's
# photo_like: a textured, side-lit ellipsoid on a textured background) as
# files, for `fur render` in bench/bench_cycles.sh:
#
#   blender -b --factory-startup --python standard_photo.py -- SIZE PHOTO.exr MASK.png

import sys

import bpy
import numpy as np


def photo_like(size):
    y, x = np.mgrid[0:size, 0:size].astype(np.float64)
    u = (x + 0.5 - 0.5 * size) / (0.42 * size)
    v = (y + 0.5 - 0.5 * size) / (0.38 * size)
    r2 = u * u + v * v
    noise = 0.05 * np.sin(x * 0.7) * np.cos(y * 0.9)
    inside = r2 < 1.0
    z = np.sqrt(np.maximum(0.0, 1.0 - r2))
    lit = 0.15 + 0.85 * np.maximum(0.0, -0.6 * u - 0.3 * v + 0.7 * z)
    sky = np.where(y < size // 2, 0.9, 0.3)
    rgb = np.stack([np.where(inside, (0.55 + noise) * lit * (1.0 - 0.15 * c), sky * (0.8 + 0.1 * c) + noise)
                    for c in range(3)], axis=2)
    return rgb, inside.astype(np.float64)


def save(path, rgb, float_file):
    h, w, _ = rgb.shape
    rgba = np.concatenate([rgb, np.ones((h, w, 1))], axis=2)[::-1]  # Blender's rows run bottom up
    image = bpy.data.images.new("out", w, h, alpha=False, float_buffer=float_file)
    if float_file:
        image.colorspace_settings.name = "Linear"
    image.pixels.foreach_set(rgba.astype(np.float32).ravel())
    image.filepath_raw = path
    image.file_format = "OPEN_EXR" if float_file else "PNG"
    image.save()


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    size, photo, mask = int(args[0]), args[1], args[2]
    rgb, inside = photo_like(size)
    save(photo, rgb, True)
    save(mask, np.repeat(inside[..., None], 3, axis=2), False)


main()
