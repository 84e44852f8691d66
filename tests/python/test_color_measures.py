"""valgus.color's colour differences, CCT, LCh forms, illuminants and
spectral CSVs, against values worked out here by hand or published (CIE 15
chromaticities, Planck's law summed with the CIE observer in NumPy)."""
import math

import numpy as np
import pytest

import valgus
import valgus.color
from valgus.color import convert, delta_E


def test_delta_e_1976_is_the_euclidean_distance():
    assert delta_E(np.array([50.0, 0, 0]), np.array([53.0, 4, 0]), "CIE 1976") == pytest.approx(5.0, abs=1e-12)


def test_delta_e_1994_weights_chroma_by_the_reference():
    # Reference C* = 5, sample grey: dL = 0, dC = -5, dH = 0, S_C = 1 + K1 * 5.
    ref, sample = np.array([50.0, 3, 4]), np.array([50.0, 0, 0])
    assert delta_E(ref, sample, "CIE 1994") == pytest.approx(5 / (1 + 0.045 * 5), abs=1e-12)
    assert delta_E(ref, sample, "CIE 1994", textiles=True) == pytest.approx(5 / (1 + 0.048 * 5), abs=1e-12)


def test_delta_e_2000_lightness_only_with_k_l():
    # Greys 50 and 60: dL' = 10, L-bar = 55, S_L = 1 + 0.015 * 25 / sqrt(20 + 25).
    s_l = 1 + 0.015 * 25 / math.sqrt(45)
    a, b = np.array([50.0, 0, 0]), np.array([60.0, 0, 0])
    assert delta_E(a, b) == pytest.approx(10 / s_l, abs=1e-12)
    assert delta_E(a, b, k_L=2) == pytest.approx(10 / (2 * s_l), abs=1e-12)
    assert delta_E(a, b, textiles=True) == pytest.approx(10 / (2 * s_l), abs=1e-12)


def test_delta_e_bad_method_and_factor():
    with pytest.raises(ValueError):
        delta_E(np.zeros(3), np.zeros(3), "CMC")
    with pytest.raises(ValueError):
        delta_E(np.zeros(3), np.zeros(3), k_C=0)


def planck_xy(kelvin):
    """Chromaticity of a blackbody (c2 = 1.4388e-2 m K), summed at 1 nm with
    the CIE 1931 observer, here in NumPy."""
    w, cmfs = valgus.color.observer("1931")
    lam = w * 1e-9
    power = 1 / (lam ** 5 * (np.exp(1.4388e-2 / (lam * kelvin)) - 1))
    xyz = power @ cmfs
    return xyz[:2] / xyz.sum()


@pytest.mark.parametrize("kelvin", [2000.0, 4000.0, 6500.0, 10000.0])
def test_cct_of_a_point_on_the_planckian_locus_is_its_temperature(kelvin):
    cct, duv = valgus.color.xy_to_CCT(planck_xy(kelvin))
    assert cct == pytest.approx(kelvin, rel=2e-4)
    assert abs(duv) < 2e-5


def test_cct_of_d65_and_vectorised_shape():
    # D65 (CIE 15, x = 0.31271, y = 0.32902): 6504 K, Duv +0.0032.
    out = valgus.color.xy_to_CCT(np.array([[[0.31271, 0.32902]] * 3] * 2))
    assert out.shape == (2, 3, 2)
    assert out[1, 2, 0] == pytest.approx(6504, abs=1)
    assert out[1, 2, 1] == pytest.approx(0.0032, abs=1e-4)
    with pytest.raises(valgus.Error):
        valgus.color.xy_to_CCT(np.array([0.2, 0.1]))  # far from the locus, beyond 100000 K
    with pytest.raises(ValueError):
        valgus.color.xy_to_CCT(np.array([0.3, 0.3, 0.3]))


def test_lch_and_oklch_are_the_polar_forms():
    lch = convert(np.array([50.0, 3, 4]), "lab", "lch")
    np.testing.assert_allclose(lch, [50, 5, math.degrees(math.atan2(4, 3))], atol=1e-9)
    oklab = convert(np.array([0.8, 0.3, 0.1]), "srgb", "oklab")
    oklch = convert(np.array([0.8, 0.3, 0.1]), "srgb", "oklch")
    hue = math.degrees(math.atan2(oklab[2], oklab[1])) % 360
    np.testing.assert_allclose(oklch, [oklab[0], math.hypot(oklab[1], oklab[2]), hue], atol=1e-9)


@pytest.mark.parametrize("name,x,y", [("F2", 0.37208, 0.37529), ("F11", 0.38052, 0.37713), ("A", 0.44757, 0.40745)])
def test_illuminant_white_points_are_cie_15s(name, x, y):
    w = np.arange(360.0, 831.0)
    xyz = valgus.color.spectrum_to_xyz(w, np.ones_like(w), illuminant=name)
    assert xyz[1] == pytest.approx(100, abs=1e-9)
    np.testing.assert_allclose(xyz[:2] / xyz.sum(), [x, y], atol=2e-4)


def test_emitter_efficacy_k():
    w = np.arange(360.0, 831.0)
    y683 = valgus.color.spectrum_to_xyz(w, np.ones_like(w), illuminant=None)[1]
    y680 = valgus.color.spectrum_to_xyz(w, np.ones_like(w), illuminant=None, k=680)[1]
    assert y680 / y683 == pytest.approx(680 / 683, rel=1e-12)


def test_read_sds_from_csv_file(tmp_path):
    path = tmp_path / "two.csv"
    path.write_text("nm,red,flat\n400,0.1,0.5\n500,0.2,0.5\n600,0.9,0.5\n")
    sds = valgus.color.read_sds_from_csv_file(str(path))
    assert list(sds) == ["red", "flat"]
    w, v = sds["red"]
    np.testing.assert_array_equal(w, [400, 500, 600])
    np.testing.assert_array_equal(v, [0.1, 0.2, 0.9])
    bad = tmp_path / "bad.csv"
    bad.write_text("400,0.1\n390,0.2\n")
    with pytest.raises(valgus.Error):
        valgus.color.read_sds_from_csv_file(str(bad))
