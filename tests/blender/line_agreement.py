"""How well two line drawings of the same view agree, pixel by pixel, with a tolerance in pixels.

Recall is the fraction of the reference's line pixels that have a candidate line pixel within the
tolerance (Euclidean, in whole pixels); precision is the reverse, the fraction of the candidate's
line pixels with a reference line pixel that near. Both count pixels, so long lines weigh as they
look. The pair picture shows candidate | reference | the overlay of the two, which marks the misses.
Plain NumPy: it runs in Blender's Python as well as the system's.
"""

import numpy as np

# A pixel with at least this much ink (0 white, 1 black) is a line pixel, in both drawings: the
# middle of an anti-aliased line's edge.
INK_THRESHOLD = 0.5


def line_pixels(ink, threshold=INK_THRESHOLD):
    """The boolean mask of line pixels of an ink image (H, W) in [0, 1]."""
    return np.asarray(ink) >= threshold


def disk_offsets(radius):
    """Every whole-pixel offset (dy, dx) within `radius` of the origin."""
    r = int(np.floor(radius))
    return [(dy, dx) for dy in range(-r, r + 1) for dx in range(-r, r + 1) if dy * dy + dx * dx <= radius * radius]


def dilate(mask, radius):
    """The pixels within `radius` of a pixel of `mask` (a disk, not a square)."""
    r = int(np.floor(radius))
    height, width = mask.shape
    padded = np.pad(mask, r)
    grown = np.zeros_like(mask)
    for dy, dx in disk_offsets(radius):
        grown |= padded[r + dy:r + dy + height, r + dx:r + dx + width]
    return grown


class Agreement:
    """Recall and precision of a candidate drawing against a reference, within `tolerance` pixels,
    and the masks they were counted on (for the overlay)."""

    def __init__(self, candidate, reference, tolerance=2.0):
        if candidate.shape != reference.shape:
            raise ValueError(f"the drawings differ in size: {candidate.shape} and {reference.shape}")
        self.candidate, self.reference = candidate, reference
        self.found = reference & dilate(candidate, tolerance)     # reference pixels the candidate has
        self.supported = candidate & dilate(reference, tolerance)  # candidate pixels the reference has
        self.reference_count = int(reference.sum())
        self.candidate_count = int(candidate.sum())
        self.recall = self.found.sum() / max(1, self.reference_count)
        self.precision = self.supported.sum() / max(1, self.candidate_count)

    def summary(self):
        return (f"recall {100 * self.recall:.1f} % of {self.reference_count} reference pixels, "
                f"precision {100 * self.precision:.1f} % of {self.candidate_count} candidate pixels")

    def overlay(self):
        """An RGB uint8 image: white paper; grey where a line pixel of either drawing has its
        counterpart within the tolerance; red where the candidate draws a line the reference has
        not (it costs precision); blue where the reference's line is missing from the candidate
        (it costs recall)."""
        image = np.full(self.reference.shape + (3,), 255, dtype=np.uint8)
        image[self.found | self.supported] = (110, 110, 110)
        image[self.candidate & ~self.supported] = (220, 30, 30)
        image[self.reference & ~self.found] = (30, 60, 230)
        return image


def ink_picture(ink):
    """An ink image (0 white, 1 black) as RGB uint8, dark lines on white."""
    grey = np.round(255.0 * (1.0 - np.clip(ink, 0.0, 1.0))).astype(np.uint8)
    return np.repeat(grey[..., None], 3, axis=2)


def pair_picture(candidate_ink, reference_ink, agreement, gap=4):
    """candidate | reference | overlay, side by side on a white strip `gap` pixels wide."""
    panels = [ink_picture(candidate_ink), ink_picture(reference_ink), agreement.overlay()]
    height = panels[0].shape[0]
    spacer = np.full((height, gap, 3), 255, dtype=np.uint8)
    row = [panels[0], spacer, panels[1], spacer, panels[2]]
    return np.concatenate(row, axis=1)
