"""Real orthonormal spherical harmonics at unit directions."""

from __future__ import annotations

import numpy as np


def real_harmonics(directions: np.ndarray, l_min: int, l_max: int) -> tuple[np.ndarray, np.ndarray]:
    """Real orthonormal spherical harmonics Y_lm of degrees l_min..l_max at unit directions.

    Parameters
    ----------
    directions : (n, 3) unit vectors.

    Returns
    -------
    basis : (K, n) values Y_lm(u_i), for each degree m = 0, then the cosine and sine rows of m = 1..l;
    degree : (K,) the degree l of each row.
    """
    from scipy.special import sph_harm_y_all

    theta = np.arccos(np.clip(directions[:, 2], -1.0, 1.0))
    phi = np.arctan2(directions[:, 1], directions[:, 0])
    every = sph_harm_y_all(l_max, l_max, theta, phi)  # (l_max + 1, 2 l_max + 1, n): [l, m], m < 0 from the end
    rows, degree = [], []
    for l in range(l_min, l_max + 1):
        for m in range(l + 1):
            y = every[l, m]
            if m == 0:
                rows.append(y.real)
                degree.append(l)
            else:
                rows += [np.sqrt(2.0) * y.real, np.sqrt(2.0) * y.imag]
                degree += [l, l]
    return np.array(rows), np.array(degree)
