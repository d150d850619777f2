# Compares Fur's fur with Blender's particle hair on the look reference's
# scenes (see scenes.py) and prints one row a scene:
#
# - dE: CIE76 colour difference (Lab, D65 white = 1) between the mean colours
#   over the object (weights: the object's mask) of Fur's composite and of
#   Blender's furry render; dE(Y) the same with Fur's mean scaled to Blender's
#   luminance, the difference of colour alone;
# - corr: Pearson correlation of the two images' luminance, each blurred by a
#   Gaussian of 4 px, over the object;
# - fringe: how far the fur reaches past the silhouette: the 95th percentile,
#   weighted by the fur's alpha, of the distance to the object of the pixels
#   outside the mask, for Fur's layer and for Blender's hair.
#
# Run by tools/look-reference:
#   blender -b --factory-startup --python measure.py -- OUT_DIR SCENE...
# The table goes to OUT_DIR/table.txt; OUT_DIR/<scene>/{bare,hair,fur}.png
# are the three as sRGB pictures for the side-by-side.

import os
import sys

import bpy
import numpy as np

BLUR_SIGMA = 4.0


def load(path, channels):
    """An image file as a float array (rows top first), linear for EXR."""
    image = bpy.data.images.load(path)
    if path.endswith(".exr"):
        image.colorspace_settings.name = "Linear"
        image.alpha_mode = "PREMUL"
    else:
        image.colorspace_settings.name = "Non-Color"  # the mask: values as stored
    w, h = image.size
    pixels = np.empty(w * h * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return pixels.reshape(h, w, 4)[::-1, :, :channels].astype(np.float64)


def save_srgb(path, rgb):
    h, w, _ = rgb.shape
    encoded = np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * np.power(np.maximum(rgb, 0.0031308), 1 / 2.4) - 0.055)
    rgba = np.concatenate([np.clip(encoded, 0.0, 1.0), np.ones((h, w, 1))], axis=2)[::-1]
    image = bpy.data.images.new(os.path.basename(path), w, h, alpha=False)
    image.pixels.foreach_set(rgba.astype(np.float32).ravel())
    image.filepath_raw = path
    image.file_format = "PNG"
    image.save()
    bpy.data.images.remove(image)


def luminance(rgb):
    return rgb @ np.array([0.2126, 0.7152, 0.0722])


def lab(rgb):
    """CIE L*a*b* of one linear Rec. 709 colour, D65 white at Y = 1."""
    to_xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = to_xyz @ rgb / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def mean_color(rgb, weight):
    return (rgb * weight[..., None]).sum(axis=(0, 1)) / weight.sum()


def blur(values, sigma):
    radius = int(3 * sigma)
    x = np.arange(-radius, radius + 1)
    kernel = np.exp(-0.5 * (x / sigma) ** 2)
    kernel /= kernel.sum()
    padded = np.pad(values, radius, mode="edge")
    rows = np.apply_along_axis(lambda r: np.convolve(r, kernel, mode="valid"), 1, padded)
    return np.apply_along_axis(lambda c: np.convolve(c, kernel, mode="valid"), 0, rows)


def distance_to(mask):
    """Euclidean distance of every pixel to the nearest pixel of the mask."""
    inside = np.argwhere(mask)
    h, w = mask.shape
    ys, xs = np.mgrid[0:h, 0:w]
    points = np.stack([ys.ravel(), xs.ravel()], axis=1)
    best = np.full(points.shape[0], np.inf)
    # Only the mask's edge can be nearest to a pixel outside it.
    edge = mask & ~(np.roll(mask, 1, 0) & np.roll(mask, -1, 0) & np.roll(mask, 1, 1) & np.roll(mask, -1, 1))
    edge_points = np.argwhere(edge) if edge.any() else inside
    for start in range(0, points.shape[0], 4096):
        chunk = points[start:start + 4096, None, :] - edge_points[None, :, :]
        best[start:start + 4096] = np.sqrt((chunk ** 2).sum(axis=2)).min(axis=1)
    best[mask.ravel()] = 0.0
    return best.reshape(h, w)


def weighted_percentile(values, weights, q):
    if weights.sum() <= 0:
        return 0.0
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cumulative, q * cumulative[-1])])


def fringe(alpha, outside, distance):
    return weighted_percentile(distance[outside], alpha[outside], 0.95)


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    out, scenes = args[0], args[1:]
    rows = [f"{'scene':<14} {'dE':>6} {'dE(Y)':>6} {'corr':>6} {'fringe Fur':>11} {'fringe Blender':>15}  (px)"]
    for name in scenes:
        folder = os.path.join(out, name)
        bare = load(os.path.join(folder, "bare.exr"), 3)
        mask = load(os.path.join(folder, "mask.png"), 1)[..., 0]
        hair = load(os.path.join(folder, "hair.exr"), 4)
        layer = load(os.path.join(folder, "fur-layer.exr"), 4)
        # Blender's hair is premultiplied (EXR); Fur's layer straight: both over the photo.
        blender = hair[..., :3] + (1.0 - hair[..., 3:]) * bare
        fur = layer[..., 3:] * layer[..., :3] + (1.0 - layer[..., 3:]) * bare

        mean_fur, mean_blender = mean_color(fur, mask), mean_color(blender, mask)
        delta_e = np.linalg.norm(lab(mean_fur) - lab(mean_blender))
        scaled = mean_fur * luminance(mean_blender) / max(luminance(mean_fur), 1e-9)
        delta_e_y = np.linalg.norm(lab(scaled) - lab(mean_blender))

        inside = mask > 0.5
        a, b = blur(luminance(fur), BLUR_SIGMA)[inside], blur(luminance(blender), BLUR_SIGMA)[inside]
        corr = float(np.corrcoef(a, b)[0, 1])

        outside = mask < 0.5
        distance = distance_to(inside)
        fringe_fur = fringe(layer[..., 3], outside, distance)
        fringe_blender = fringe(hair[..., 3], outside, distance)
        rows.append(f"{name:<14} {delta_e:6.1f} {delta_e_y:6.1f} {corr:6.2f} {fringe_fur:11.1f} {fringe_blender:15.1f}")

        for picture, rgb in ("bare", bare), ("hair", blender), ("fur", fur):
            save_srgb(os.path.join(folder, picture + ".png"), rgb)
    with open(os.path.join(out, "table.txt"), "w") as f:
        f.write("\n".join(rows) + "\n")


main()
