"""surgery_planner.compare, and the arrays every function refuses."""
import numpy as np
import pytest

import surgery_planner as sp


def test_a_mesh_compared_with_itself_is_zero_everywhere(phantom):
    V, F, markers = phantom
    result = sp.compare(V, F, V, F, markers=markers)
    assert result.distance_mm.shape == (len(result.V),)
    assert np.abs(result.distance_mm).max() == 0.0
    d = result.report["distance"]
    assert d["everywhere"]["max_abs_mm"] == 0.0 and d["inside_outline"]["max_abs_mm"] == 0.0
    assert abs(result.report["volume_between_cm3"]) < 1e-9
    assert result.report["module"] == "compare" and result.report["file_unit"] == "mm"
    np.testing.assert_allclose(result.V, V, rtol=0, atol=1e-9)  # aligned onto itself (by a transform ~ identity)
    with pytest.raises(sp.InputError, match="--keep-fraction"):
        sp.compare(V, F, V, F, keep_fraction=2)


def test_a_shifted_copy_is_measured_after_no_alignment(phantom):
    V, F, _ = phantom
    result = sp.compare(V, F, V + np.array([0.0, 0.0, 1.0]), F, align="none")
    # 1 mm along z: the distance to A is at most 1 mm, and its largest values are close to 1.
    assert 0.9 < np.abs(result.distance_mm).max() <= 1.0 + 1e-9


@pytest.mark.parametrize("bad_V, error, message", [
    (lambda V: V.astype(np.float32), TypeError, "V must have dtype float64, not float32"),
    (lambda V: V[:, :2].copy(), ValueError, r"V must have shape \(#V, 3\), not \(10242, 2\)"),
    (lambda V: V.reshape(-1), ValueError, r"V must have shape \(#V, 3\), not \(30726,\)"),
    (lambda V: V.tolist(), TypeError, "V must be a numpy array"),
])
def test_vertices_of_the_wrong_dtype_or_shape_are_refused(phantom, bad_V, error, message):
    V, F, markers = phantom
    with pytest.raises(error, match=message):
        sp.fat_grafting(bad_V(V), F, markers, 10)


@pytest.mark.parametrize("bad_F, error, message", [
    (lambda F: F.astype(np.float64), TypeError, "F must have an integer dtype, not float64"),
    (lambda F: F.astype(bool), TypeError, "F must have an integer dtype, not bool"),
    (lambda F: F[:, :2].copy(), ValueError, r"F must have shape \(#F, 3\)"),
    (lambda F: np.where(F == 7, 10242, F), ValueError, r"F\[\d+\] refers to vertex 10242, but there are 10242 vertices"),
    (lambda F: np.where(F == 7, -1, F), ValueError, r"refers to vertex -1"),
])
def test_triangles_of_the_wrong_dtype_shape_or_range_are_refused(phantom, bad_F, error, message):
    V, F, markers = phantom
    with pytest.raises(error, match=message):
        sp.fat_grafting(V, bad_F(F), markers, 10)


def test_markers_of_the_wrong_shape_are_refused(phantom):
    V, F, markers = phantom
    with pytest.raises(ValueError, match=r"markers must have shape \(#M, 3\), not \(8, 2\)"):
        sp.fat_grafting(V, F, markers[:, :2].copy(), 10)
    with pytest.raises(TypeError, match="landmarks_a must have dtype float64"):
        sp.compare(V, F, V, F, align="landmarks", landmarks_a=markers.astype(np.int64), landmarks_b=markers)


def test_any_strides_and_integer_widths_are_read_alike(phantom, array_run):
    V, F, markers = phantom
    plain = array_run.report
    strided = sp.fat_grafting(np.asfortranarray(V), F.astype(np.uint16), np.asfortranarray(markers), 10).report
    for key in ("area_cm2", "volume_before_cm3", "volume_after_cm3", "injected_cm3"):
        assert strided[key] == plain[key], key
