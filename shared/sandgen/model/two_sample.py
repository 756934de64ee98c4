"""The classifier two-sample test (C2ST): can a classifier tell generated grains from reference grains?

Each grain becomes a vector of rotation-invariant surface features that no sampler is conditioned on
(surface_features): the spherical-harmonic power of its log-radius field by degree, the moments of
the field's fine residual, the dihedral angles between neighbouring faces (flat faces, edges, concave
folds), the angle deficits at the vertices (corners, saddles) and the true sphericity, angles read at
0.1 degrees (ANGLE_RESOLUTION: far above rounding, far below a facet's edge). Scale, size, C/F/E and
convexity are left out: the default sampler is given them. A gradient-boosted tree
classifier is cross-validated on the pooled features (stratified folds); its held-out accuracy is
0.5 for sets that cannot be told apart.

Chance: with labels exchangeable the held-out accuracy of N grains has a standard deviation near
0.5 / sqrt(N), so the 99.9 % bound is 0.5 + 3.090 * 0.5 / sqrt(N) (0.528 for 1,536 against 1,542),
the bound the test holds. A label-permutation null checks it: the same cross-validation on shuffled
labels; its mean, spread and its own normal 99.9 % bound are reported beside (`null`). Cross-validated
predictions are not independent, so that spread comes out somewhat above the binomial one.
"""

from __future__ import annotations

import numpy as np

from sandgen.geometry.harmonics import real_harmonics

#: z of the one-sided 99.9 % bound.
Z_999 = 3.090
#: Degrees of the spherical-harmonic power spectrum (degree 0 is the size, which is left out).
SH_DEGREES = 12
#: Degree below which the log-radius field is the coarse form; the residual above it is the fine structure.
COARSE_DEGREE = 4
QUANTILES = (0.05, 0.25, 0.5, 0.75, 0.95, 0.99)
#: Angles (dihedral angles, angle deficits) below this are zero at the features' resolution, and a fold
#: that flat is neither convex nor concave. On a flat facet both angles are zero up to rounding (about
#: 1e-4 degrees for float32 vertices), and whether that rounding comes out positive or negative says
#: nothing of the shape, yet a classifier can tell two number formats of one set apart by it.
ANGLE_RESOLUTION = np.radians(0.1)


def _solid_angle_weights(u: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Quadrature weights of unit directions u (n, 3): a third of the solid angle of each spherical
    triangle a vertex belongs to (they sum to 4 pi for a star-shaped mesh)."""
    a, b, c = u[faces[:, 0]], u[faces[:, 1]], u[faces[:, 2]]
    num = np.abs(np.einsum("ij,ij->i", a, np.cross(b, c)))
    den = 1.0 + (a * b).sum(1) + (b * c).sum(1) + (c * a).sum(1)
    omega = 2.0 * np.arctan2(num, den)
    w = np.zeros(len(u))
    for k in range(3):
        np.add.at(w, faces[:, k], omega / 3.0)
    return w


def _edge_geometry(vertices: np.ndarray, faces: np.ndarray):
    """Per interior edge: the angle between its two faces' normals (radians) and whether it folds
    inward (concave); per face: unit normals and areas."""
    tri = vertices[faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    normal = cross / np.maximum(2.0 * area, 1e-300)[:, None]
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    owner = np.tile(np.arange(len(faces)), 3)
    opposite = np.concatenate([faces[:, 2], faces[:, 0], faces[:, 1]])
    key = np.sort(edges, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    key, owner, opposite = key[order], owner[order], opposite[order]
    pair = np.flatnonzero((key[1:] == key[:-1]).all(axis=1))
    f1, f2 = owner[pair], owner[pair + 1]
    cos = np.clip((normal[f1] * normal[f2]).sum(1), -1.0, 1.0)
    angle = _resolved(np.arccos(cos))
    # the second face's far vertex above the first face's plane: the edge folds inward
    lift = ((vertices[opposite[pair + 1]] - vertices[key[pair, 0]]) * normal[f1]).sum(1)
    return angle, (lift > 0) & (angle > 0), area


def _resolved(angle: np.ndarray) -> np.ndarray:
    """Angles (radians) with those smaller in magnitude than ANGLE_RESOLUTION set to zero."""
    return np.where(np.abs(angle) < ANGLE_RESOLUTION, 0.0, angle)


def _angle_deficits(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """2 pi minus the sum of the face angles at each vertex (discrete Gaussian curvature)."""
    tri = vertices[faces]
    total = np.zeros(len(vertices))
    for k in range(3):
        a = tri[:, (k + 1) % 3] - tri[:, k]
        b = tri[:, (k + 2) % 3] - tri[:, k]
        cos = (a * b).sum(1) / np.maximum(np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1), 1e-300)
        np.add.at(total, faces[:, k], np.arccos(np.clip(cos, -1.0, 1.0)))
    return _resolved(2.0 * np.pi - total)


def feature_names() -> list[str]:
    """The names of surface_features' entries, in order."""
    names = [f"sh_power_l{l}" for l in range(1, SH_DEGREES + 1)]
    names += ["fine_residual_log_rms", "fine_residual_skew", "fine_residual_kurtosis"]
    names += [f"dihedral_q{int(100 * q)}" for q in QUANTILES]
    names += ["dihedral_mean", "dihedral_std", "dihedral_flat_2deg", "dihedral_flat_5deg", "dihedral_sharp_20deg",
              "dihedral_sharp_45deg", "concave_edge_fraction", "concave_edge_mean"]
    names += [f"deficit_q{int(100 * q)}" for q in QUANTILES]
    names += ["deficit_std", "saddle_vertex_fraction", "sphericity"]
    return names


def surface_features(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Rotation- and scale-invariant surface features of one closed mesh (feature_names gives them).

    Parameters
    ----------
    vertices : (n, 3) mesh vertices (any unit); faces : (m, 3) outward triangles.

    Returns
    -------
    (len(feature_names()),) float64.
    """
    from scipy.stats import kurtosis, skew

    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    tri = v[f]
    signed = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])) / 6.0
    volume = signed.sum()
    centre = (signed[:, None] * tri.sum(1) / 4.0).sum(0) / volume if abs(volume) > 0 else v.mean(0)
    rel = v - centre
    r = np.linalg.norm(rel, axis=1)
    u = rel / np.maximum(r, 1e-300)[:, None]
    log_r = np.log(np.maximum(r, 1e-300))
    log_r -= log_r.mean()
    basis, degree = real_harmonics(u, 0, SH_DEGREES)
    basis = basis.T
    coef = basis.T @ (_solid_angle_weights(u, f) * log_r)  # quadrature over the sphere of directions
    power = np.array([np.sum(coef[degree == l] ** 2) for l in range(1, SH_DEGREES + 1)])
    coarse = basis[:, degree <= COARSE_DEGREE] @ coef[degree <= COARSE_DEGREE]
    fine = log_r - coarse
    feats = [np.log(power + 1e-12), [np.log(fine.std() + 1e-12), skew(fine), kurtosis(fine)]]

    angle, concave, area = _edge_geometry(v, f)
    deg = np.degrees(angle)
    feats += [np.quantile(deg, QUANTILES),
              [deg.mean(), deg.std(), (deg < 2).mean(), (deg < 5).mean(), (deg > 20).mean(), (deg > 45).mean(),
               concave.mean(), deg[concave].mean() if concave.any() else 0.0]]
    deficit = _angle_deficits(v, f)
    feats += [np.quantile(deficit, QUANTILES), [deficit.std(), (deficit < 0).mean()]]
    sphericity = np.pi ** (1.0 / 3.0) * np.cbrt(6.0 * abs(volume)) ** 2 / area.sum()
    feats.append([sphericity])
    return np.concatenate([np.asarray(x, dtype=np.float64).ravel() for x in feats])


def feature_matrix(meshes, progress: bool = False, desc: str = "features") -> np.ndarray:
    """(N, F) surface_features of (vertices, faces) pairs."""
    from tqdm.auto import tqdm

    return np.stack([surface_features(v, f) for v, f in tqdm(meshes, desc=desc, unit="grain", disable=not progress)])


def _cv_accuracy(x: np.ndarray, y: np.ndarray, folds: int, seed: int) -> tuple[float, np.ndarray]:
    """Held-out accuracy of the classifier over stratified folds, and its held-out probabilities.

    The trees are grown on one thread: at these sizes OpenMP's threads cost more than they share (several
    times slower on a busy machine), and the result does not depend on the thread count."""
    from sklearn.ensemble import HistGradientBoostingClassifier
    from sklearn.model_selection import StratifiedKFold
    from threadpoolctl import threadpool_limits

    prob = np.empty(len(y))
    with threadpool_limits(1):
        for train, test in StratifiedKFold(folds, shuffle=True, random_state=seed).split(x, y):
            clf = HistGradientBoostingClassifier(max_iter=150, learning_rate=0.1, max_leaf_nodes=15,
                                                 l2_regularization=1.0, random_state=seed)
            clf.fit(x[train], y[train])
            prob[test] = clf.predict_proba(x[test])[:, 1]
    return float(((prob > 0.5) == (y == 1)).mean()), prob


def chance_bound(n: int, m: int) -> float:
    """The 99.9 % bound of the held-out accuracy of a classifier that cannot tell the sets apart."""
    return 0.5 + Z_999 * 0.5 / np.sqrt(n + m)


def classifier_two_sample(a: np.ndarray, b: np.ndarray, folds: int = 5, permutations: int = 10, seed: int = 0,
                          progress: bool = False) -> dict:
    """The C2ST of feature sets a (n, F) and b (m, F).

    Returns
    -------
    {"accuracy", "bound", "passed", "n", "m", "folds", "classifier", "null": {permutations, mean, std,
     max, bound}, "analytic_bound", "p_value", "top_features": [(name, |standardised mean gap|)...]}
    """
    from tqdm.auto import tqdm

    if min(len(a), len(b)) < 2 * folds:
        raise ValueError(f"the two-sample test needs at least {2 * folds} grains a side, got {len(a)} and {len(b)}")
    x = np.concatenate([a, b])
    x = np.where(np.isfinite(x), x, 0.0)
    y = np.concatenate([np.zeros(len(a), int), np.ones(len(b), int)])
    accuracy, _ = _cv_accuracy(x, y, folds, seed)
    rng = np.random.default_rng(seed)
    null = np.array([_cv_accuracy(x, rng.permutation(y), folds, seed + 1 + k)[0]
                     for k in tqdm(range(permutations), desc="c2st null", unit="perm", disable=not progress)])
    analytic = float(chance_bound(len(a), len(b)))
    null_bound = float(null.mean() + Z_999 * null.std(ddof=1)) if permutations > 1 else analytic
    bound = analytic
    pooled = x.std(0)
    gap = np.abs(a.mean(0) - b.mean(0)) / np.where(pooled > 0, pooled, 1.0)
    names = feature_names() if x.shape[1] == len(feature_names()) else [f"f{i}" for i in range(x.shape[1])]
    top = [(names[i], float(gap[i])) for i in np.argsort(gap)[::-1][:5]]
    return {"accuracy": accuracy, "bound": bound, "passed": accuracy <= bound, "n": len(a), "m": len(b),
            "folds": folds, "classifier": "gradient-boosted trees (150 rounds, 15 leaves)",
            "null": {"permutations": permutations, "mean": float(null.mean()) if permutations else None,
                     "std": float(null.std(ddof=1)) if permutations > 1 else None,
                     "max": float(null.max()) if permutations else None, "bound": null_bound},
            "analytic_bound": analytic,
            "p_value": float((1 + (null >= accuracy).sum()) / (1 + permutations)),
            "top_features": top}
