"""The cone registry: one map position per colour from many sightings, without ROS.

Each sighting (colour, map position, confidence, range) joins the nearest cluster of its colour
within `merge_radius`, or starts a new one. A cluster's position is a robust weighted mean of
its sightings: the weight of a sighting is its confidence over its position variance (which
grows with the range: sigma = sigma_base + sigma_per_m * range), and sightings further than
`outlier_gate` from the cluster's weighted median are left out. The colour's cone is the
cluster with the largest total weight, reported once it has `min_sightings`: a single wrong
sighting (a reflection, a misclassified blob) can neither move a well-seen cone nor create
one. (The BotLab report kept only the single highest-confidence sighting; one bad but confident
sighting then decided the cone's position.)
"""
import math

from mbot_vision.cones import COLOURS


class Cluster:
    def __init__(self, max_sightings):
        self.sightings = []  # (x, y, weight, confidence)
        self.max_sightings = max_sightings
        self.count = 0
        self.best_confidence = 0.0

    def add(self, x, y, w, confidence):
        self.sightings.append((x, y, w, confidence))
        if len(self.sightings) > self.max_sightings:
            # Keep the most informative ones: drop the lowest weight.
            k = min(range(len(self.sightings)), key=lambda i: self.sightings[i][2])
            del self.sightings[k]
        self.count += 1
        self.best_confidence = max(self.best_confidence, confidence)

    def weight(self):
        return sum(s[2] for s in self.sightings)

    def median(self):
        return (_weighted_median([s[0] for s in self.sightings], [s[2] for s in self.sightings]),
                _weighted_median([s[1] for s in self.sightings], [s[2] for s in self.sightings]))

    def estimate(self, gate):
        mx, my = self.median()
        inl = [s for s in self.sightings if math.hypot(s[0] - mx, s[1] - my) <= gate] or self.sightings
        total = sum(s[2] for s in inl)
        return (sum(s[0] * s[2] for s in inl) / total, sum(s[1] * s[2] for s in inl) / total, len(inl))


def _weighted_median(values, weights):
    order = sorted(range(len(values)), key=lambda i: values[i])
    half = 0.5 * sum(weights)
    acc = 0.0
    for i in order:
        acc += weights[i]
        if acc >= half:
            return values[i]
    return values[order[-1]]


class RegistryEntry:
    __slots__ = ("colour", "x", "y", "confidence", "sightings")

    def __init__(self, colour, x, y, confidence, sightings):
        self.colour, self.x, self.y, self.confidence, self.sightings = colour, x, y, confidence, sightings

    def __repr__(self):
        return "RegistryEntry(%s, %.3f, %.3f, conf %.2f, %d)" % (self.colour, self.x, self.y, self.confidence,
                                                                self.sightings)


class ConeRegistry:
    """See the module docstring. Parameters in metres."""

    def __init__(self, merge_radius=0.3, outlier_gate=0.12, min_sightings=2, sigma_base=0.02, sigma_per_m=0.04,
                 max_sightings=200):
        if not (merge_radius > 0 and outlier_gate > 0 and sigma_base > 0 and sigma_per_m >= 0):
            raise ValueError("merge_radius, outlier_gate and sigma_base must be > 0, sigma_per_m >= 0")
        if min_sightings < 1 or max_sightings < 1:
            raise ValueError("min_sightings and max_sightings must be >= 1")
        self.merge_radius, self.outlier_gate, self.min_sightings = merge_radius, outlier_gate, int(min_sightings)
        self.sigma_base, self.sigma_per_m, self.max_sightings = sigma_base, sigma_per_m, int(max_sightings)
        self.clusters = {c: [] for c in COLOURS}

    def add(self, colour, x, y, confidence, range_m):
        """Adds one sighting; False (ignored) for an unknown colour or a non-finite value."""
        if colour not in self.clusters:
            return False
        if not all(math.isfinite(v) for v in (x, y, confidence, range_m)) or confidence <= 0.0:
            return False
        sigma = self.sigma_base + self.sigma_per_m * max(0.0, range_m)
        w = min(1.0, confidence) / (sigma * sigma)
        best, best_d = None, self.merge_radius
        for c in self.clusters[colour]:
            mx, my = c.median()
            d = math.hypot(x - mx, y - my)
            if d <= best_d:
                best, best_d = c, d
        if best is None:
            best = Cluster(self.max_sightings)
            self.clusters[colour].append(best)
        best.add(x, y, w, confidence)
        return True

    def entry(self, colour):
        """The colour's RegistryEntry, or None when no cluster has min_sightings yet."""
        cands = [c for c in self.clusters.get(colour, []) if c.count >= self.min_sightings]
        if not cands:
            return None
        c = max(cands, key=Cluster.weight)
        x, y, _ = c.estimate(self.outlier_gate)
        return RegistryEntry(colour, x, y, c.best_confidence, c.count)

    def entries(self):
        """Every known cone in rainbow order (red, orange, yellow, green, blue, violet)."""
        return [e for e in (self.entry(c) for c in COLOURS) if e is not None]

    def clear(self):
        self.clusters = {c: [] for c in COLOURS}

    def to_yaml_dict(self, frame_id="map"):
        """What save_cones writes: {frame_id, cones: [{colour, x, y, confidence, sightings}]} in
        rainbow order."""
        return {"frame_id": frame_id,
                "cones": [{"colour": e.colour, "x": round(float(e.x), 4), "y": round(float(e.y), 4),
                           "confidence": round(float(e.confidence), 3), "sightings": int(e.sightings)}
                          for e in self.entries()]}
