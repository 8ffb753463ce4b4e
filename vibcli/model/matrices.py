"""The three matrix forms a system's M, K and C take, behind one small interface.

* :class:`Diagonal` — point masses and discs: ``values`` (n,).
* :class:`Links` — a network of two-ended elements (springs, dampers): ``nodes`` (s, 2) DOF
  indices with ``n`` standing for ground, ``values`` (s,).  Never formed as a dense n×n matrix
  unless asked: products go through the link differences, so a 100,000-mass chain costs O(s).
* :class:`Dense` — any symmetric matrix (the matrix form, rigid bodies, springs at angles).
* :class:`Sparse` — a large assembled matrix (finite elements): scipy.sparse CSR, never formed
  densely unless asked.

Each gives ``dense()``, ``times(x)`` (the product with x of shape (n,) or (n, m)), ``diagonal()``,
``abs_times(x)`` (|A||x|), ``rounding_scale(x)`` (what bounds the rounding error of ``times``),
``sparse()`` (scipy CSC, for the sparse eigensolver) and ``is_diagonal``.  Units are those of
the matrix: kg, N/m, N·s/m (kg·m², N·m/rad, N·m·s/rad for torsional systems).
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

__all__ = ["Diagonal", "Links", "Dense", "Operator", "SPARSE_LINKS", "components"]

#: Networks this large apply their links through scipy.sparse incidence matrices (smaller ones by
#: numpy's gathers and sums, as fast at these sizes and without importing scipy.sparse: 0.3 s).
SPARSE_LINKS = 20_000


class Diagonal:
    """A diagonal matrix from its ``values`` (n,)."""

    is_diagonal = True

    def __init__(self, values: np.ndarray) -> None:
        self.values = np.asarray(values, dtype=float)
        self.n = self.values.shape[0]

    def dense(self) -> np.ndarray:
        return np.diag(self.values)

    def diagonal(self) -> np.ndarray:
        return self.values.copy()

    def times(self, x: np.ndarray) -> np.ndarray:
        return (self.values * x.T).T

    def abs_times(self, x: np.ndarray) -> np.ndarray:
        return (np.abs(self.values) * np.abs(x).T).T

    def rounding_scale(self, x: np.ndarray) -> np.ndarray:
        return self.abs_times(x)

    def sparse(self):
        import scipy.sparse as sp

        return sp.diags(self.values, format="csc")


class Dense:
    """A dense symmetric matrix ``array`` (n, n)."""

    def __init__(self, array: np.ndarray) -> None:
        self.array = np.asarray(array, dtype=float)
        self.n = self.array.shape[0]

    @cached_property
    def is_diagonal(self) -> bool:
        return bool(np.count_nonzero(self.array - np.diag(np.diag(self.array))) == 0)

    def dense(self) -> np.ndarray:
        return self.array

    def diagonal(self) -> np.ndarray:
        return np.diag(self.array).copy()

    def times(self, x: np.ndarray) -> np.ndarray:
        return self.array @ x

    def abs_times(self, x: np.ndarray) -> np.ndarray:
        return np.abs(self.array) @ np.abs(x)

    def rounding_scale(self, x: np.ndarray) -> np.ndarray:
        return self.abs_times(x)

    def sparse(self):
        import scipy.sparse as sp

        return sp.csc_matrix(self.array)


class Sparse:
    """A large symmetric (or, for G, skew) matrix as scipy.sparse CSR ``matrix`` (n, n).

    scipy is imported by whoever builds one (the assembler of a large model), never at start-up.
    """

    def __init__(self, matrix) -> None:
        self.matrix = matrix.tocsr()
        self.n = self.matrix.shape[0]

    @cached_property
    def is_diagonal(self) -> bool:
        coo = self.matrix.tocoo()
        return bool(np.all((coo.row == coo.col) | (coo.data == 0)))

    def dense(self) -> np.ndarray:
        return self.matrix.toarray()

    def diagonal(self) -> np.ndarray:
        return np.asarray(self.matrix.diagonal(), dtype=float)

    def times(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(self.matrix @ x)

    def abs_times(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(abs(self.matrix) @ np.abs(x))

    def rounding_scale(self, x: np.ndarray) -> np.ndarray:
        return self.abs_times(x)

    def sparse(self):
        return self.matrix.tocsc()


class Links:
    """Σₛ valueₛ·gₛgₛᵀ with gₛ = e_a − e_b for the links (a, b) in ``nodes``; index n is ground.

    Parameters
    ----------
    n : int
        Number of DOFs.
    nodes : ndarray of int, shape (s, 2)
        The two ends of each link, ``n`` for ground.
    values : ndarray, shape (s,)
        Stiffness (N/m) or damping (N·s/m) of each link.
    names : tuple of str, optional
        The element each link is (a spring's name), for the reports; empty for a chain.
    """

    is_diagonal = False

    def __init__(self, n: int, nodes: np.ndarray, values: np.ndarray, names: tuple[str, ...] = ()) -> None:
        self.n = n
        self.nodes = np.asarray(nodes, dtype=np.intp).reshape(-1, 2)
        self.values = np.asarray(values, dtype=float)
        self.names = tuple(names)

    @property
    def _large(self) -> bool:
        return self.n >= SPARSE_LINKS

    def dense(self) -> np.ndarray:
        n = self.n
        A = np.zeros((n + 1, n + 1))
        i, j = self.nodes[:, 0], self.nodes[:, 1]
        np.add.at(A, (i, i), self.values)
        np.add.at(A, (j, j), self.values)
        np.add.at(A, (i, j), -self.values)
        np.add.at(A, (j, i), -self.values)
        return A[:n, :n]

    def sparse(self):
        import scipy.sparse as sp

        D = self._incidence[0]
        return (D.T @ sp.diags(self.values) @ D).tocsc()

    @cached_property
    def _groups(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Both link ends sorted by node: (order, group starts, node of each group)."""
        ends = np.concatenate([self.nodes[:, 0], self.nodes[:, 1]])
        order = np.argsort(ends, kind="stable")
        ordered = ends[order]
        starts = np.flatnonzero(np.r_[True, ordered[1:] != ordered[:-1]])
        return order, starts, ordered[starts]

    @cached_property
    def _incidence(self) -> tuple:
        """Sparse D (s×n: +1 at a link's first end, −1 at its second) and A = |D|, with their
        transposes; ground columns dropped."""
        import scipy.sparse as sp

        n, s = self.n, len(self.values)
        rows = np.arange(s)

        def ends(col: int):
            keep = self.nodes[:, col] < n
            return sp.csr_matrix((np.ones(int(keep.sum())), (rows[keep], self.nodes[keep, col])), shape=(s,
                                                                                                         n))

        first, second = ends(0), ends(1)
        D, A = (first - second).tocsr(), (first + second).tocsr()
        return D, D.T.tocsr(), A, A.T.tocsr()

    def differences(self, x: np.ndarray) -> np.ndarray:
        """x_a − x_b for every link (ground at 0): x shape (n, m) → (s, m)."""
        if self._large:
            return self._incidence[0] @ x
        padded = np.vstack([x, np.zeros((1, x.shape[1]))])
        return padded[self.nodes[:, 0]] - padded[self.nodes[:, 1]]

    def _sum(self, per_link: np.ndarray, sign: float) -> np.ndarray:
        """Σ over links of per_link at the first end and sign·per_link at the second: (s, m) → (n, m)."""
        if self._large:
            return (self._incidence[1] if sign < 0 else self._incidence[3]) @ per_link
        order, starts, nodes = self._groups
        stacked = np.concatenate([per_link, sign * per_link])[order]
        out = np.zeros((self.n + 1, per_link.shape[1]))
        out[nodes] = np.add.reduceat(stacked, starts, axis=0)
        return out[: self.n]

    def _columns(self, x: np.ndarray, fn) -> np.ndarray:
        flat = x.ndim == 1
        out = fn(x[:, None] if flat else x)
        return out[:, 0] if flat else out

    def times(self, x: np.ndarray) -> np.ndarray:
        return self._columns(x, lambda p: self._sum(self.values[:, None] * self.differences(p), -1.0))

    def abs_times(self, x: np.ndarray) -> np.ndarray:
        def fn(p):
            a = np.abs(p)
            if self._large:
                sums = self._incidence[2] @ a
            else:
                padded = np.vstack([a, np.zeros((1, a.shape[1]))])
                sums = padded[self.nodes[:, 0]] + padded[self.nodes[:, 1]]
            return self._sum(np.abs(self.values)[:, None] * sums, 1.0)

        return self._columns(x, fn)

    def rounding_scale(self, x: np.ndarray) -> np.ndarray:
        """Σₛ |valueₛ (x_a − x_b)| at each node: each link force is rounded once (small for the
        smooth low modes of a chain, where |K||x| would be large)."""
        return self._columns(x, lambda p: self._sum(np.abs(self.values[:, None] * self.differences(p)), 1.0))

    def diagonal(self) -> np.ndarray:
        return self._sum(self.values[:, None], 1.0)[:, 0]

    def to_ground(self) -> np.ndarray:
        """The total value of the links from each DOF to ground, shape (n,)."""
        out = np.zeros(self.n)
        for col in (0, 1):
            grounded = self.nodes[:, 1 - col] == self.n
            np.add.at(out, self.nodes[grounded, col], self.values[grounded])
        return out


def components(n: int, nodes: np.ndarray) -> np.ndarray:
    """Connected-component roots of n nodes plus ground (index n), shape (n + 1,): the smallest node
    of each component, for the links ``nodes`` (s, 2) (union–find below SPARSE_LINKS links, some
    10 ms for 20 000, without importing scipy.sparse and csgraph: 0.5 s; scipy's csgraph above)."""
    if len(nodes) < SPARSE_LINKS:
        parent = list(range(n + 1))

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for a, b in nodes.tolist():
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
        return np.array([find(i) for i in range(n + 1)])
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    graph = sp.csr_matrix((np.ones(len(nodes)), (nodes[:, 0], nodes[:, 1])), shape=(n + 1, n + 1))
    _, labels = connected_components(graph, directed=False)
    first = np.full(labels.max() + 1, n + 1)
    np.minimum.at(first, labels, np.arange(n + 1))
    return first[labels]


Operator = Diagonal | Links | Dense | Sparse
