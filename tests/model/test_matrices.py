"""The network operators (Links: Σ value·(eₐ − e_b)(eₐ − e_b)ᵀ) against their dense matrices, by numpy's
gathers and sums (below SPARSE_LINKS DOFs) and by scipy.sparse incidence matrices (above), and the
rigid-body count of a spring network by union–find and by scipy's connected components."""

from __future__ import annotations

import numpy as np
import pytest

from vibcli.model import build, matrices
from vibcli.model.matrices import Links


def _network(n: int, seed: int) -> Links:
    """A random network of n DOFs: a grounded chain, links between random pairs, a free island."""
    rng = np.random.default_rng(seed)
    chain = np.column_stack([np.r_[n, np.arange(n - 4)], np.arange(n - 3)])
    extra = rng.integers(0, n - 3, size=(n // 2, 2))
    extra = extra[extra[:, 0] != extra[:, 1]]
    island = np.array([[n - 3, n - 2], [n - 2, n - 1]])  # not connected to ground
    nodes = np.vstack([chain, extra, island])
    return Links(n, nodes, rng.uniform(0.5, 2.0, len(nodes)))


@pytest.mark.parametrize("sparse", [False, True], ids=["numpy", "scipy.sparse"])
def test_links_apply_their_dense_matrix(sparse, monkeypatch):
    monkeypatch.setattr(matrices, "SPARSE_LINKS", 10 if sparse else 10**9)
    links = _network(300, 3)
    A = links.dense()
    x = np.random.default_rng(4).standard_normal((300, 7))
    np.testing.assert_allclose(links.times(x), A @ x, rtol=0, atol=1e-13 * np.abs(A).sum(axis=1).max())
    np.testing.assert_allclose(links.abs_times(x), np.abs(A) @ np.abs(x), rtol=1e-13)
    np.testing.assert_allclose(links.diagonal(), np.diag(A), rtol=1e-15)
    forces = links.values[:, None] * (np.vstack([x, np.zeros((1, 7))])[links.nodes[:, 0]]
                                       - np.vstack([x, np.zeros((1, 7))])[links.nodes[:, 1]])
    scale = np.zeros((301, 7))
    np.add.at(scale, links.nodes[:, 0], np.abs(forces))
    np.add.at(scale, links.nodes[:, 1], np.abs(forces))
    np.testing.assert_allclose(links.rounding_scale(x), scale[:300], rtol=1e-13)


@pytest.mark.parametrize("scipy_graph", [False, True], ids=["union-find", "csgraph"])
def test_free_spring_networks_are_found_either_way(scipy_graph, monkeypatch):
    monkeypatch.setattr(matrices, "SPARSE_LINKS", 10 if scipy_graph else 10**9)
    links = _network(300, 5)
    shapes = build._rigid_shapes(300, links.nodes)
    assert shapes.shape == (300, 1)  # the island of three, and only it
    assert shapes[:, 0].tolist() == [0.0] * 297 + [1.0] * 3
