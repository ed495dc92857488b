"""Contact constants and static overlaps against the hand values of the foundation issue (Eqs. 3-4)."""

import math

import numpy as np
import pytest

from granchain_ros.physics import chain_constants, load_scene
from granchain_ros.physics.contact import contact_coefficients


@pytest.fixture
def scene():
    return load_scene("paper-6")


def test_sphere_mass(scene):
    assert chain_constants(scene).mass == pytest.approx(4.1013e-6, rel=1e-4)


def test_hertz_coefficients(scene):
    k_horn, k_chain, k_wall = contact_coefficients(scene)
    assert k_chain == pytest.approx(2.3283e9, rel=1e-4)  # sqrt(2R)/3 theta_m
    assert k_horn == pytest.approx(3.2927e9, rel=1e-4)  # 4 sqrt(R)/3 theta_l
    assert k_wall == pytest.approx(8.2203e7, rel=1e-4)  # 4 sqrt(R)/3 theta_r


def test_static_overlaps_at_12_mN(scene):
    c = chain_constants(scene)
    assert scene.precompression == 0.012
    assert c.static_overlap[0] == pytest.approx(2.368e-8, rel=1e-4)
    assert np.allclose(c.static_overlap[1:-1], 2.984e-8, rtol=1e-4)
    # The issue quotes 2.772e-7, this value rounded to four digits; by hand,
    # (0.012 / 8.2203e7)^(2/3) = exp(2/3 ln 1.45980e-10) = 2.7724e-7.
    assert c.static_overlap[-1] == pytest.approx(2.7724e-7, rel=1e-4)
    assert round(c.static_overlap[-1], 10) == 2.772e-7
    # Each static overlap carries exactly F0 (Eq. 4 inverts the Hertz law).
    assert np.allclose(c.stiffness * c.static_overlap**1.5, 0.012, rtol=1e-12)


def test_no_precompression_means_no_static_overlap():
    scene = load_scene("paper-6", {"effects": ["contact_damping"], "precompression": None, "horn.q_factor": None})
    assert not chain_constants(scene).static_overlap.any()


def test_custom_materials_match_named_ones():
    named = load_scene("paper-3")
    custom = load_scene(
        "paper-3",
        {
            "chain.material": None,
            "chain.density": 7833.0,
            "chain.youngs_modulus": 201e9,
            "chain.poisson_ratio": 0.3,
            "wall.material": None,
            "wall.youngs_modulus": 2.45e9,
            "wall.poisson_ratio": 0.35,
        },
    )
    assert np.allclose(chain_constants(named).stiffness, chain_constants(custom).stiffness, rtol=1e-15)
    assert math.isclose(chain_constants(named).mass, chain_constants(custom).mass)
