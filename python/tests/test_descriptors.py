"""ruda.descriptors and ruda.task_scores: the tasks' figures of given results."""

import math

import numpy as np
import pytest

import ruda


@pytest.fixture(scope="module")
def results():
    genomes = ruda.random_genomes(4, 8)
    genomes[2, 5] = np.nan
    return ruda.Engine(threads=2).evaluate(genomes)


def expected_cell(coordinates):
    # the 5-level grid of hand_coded_grids.h, written out independently
    cell = 0
    for v in coordinates:
        cell = cell * 5 + min(4, max(0, int(math.floor(v * 4 + 0.5))))
    return cell


def test_hand_coded_cells(results):
    d = ruda.descriptors(results)
    for i in range(len(results["valid"])):
        if not results["valid"][i]:
            assert d["duty_factor_cell"][i] == -1 and d["body_orientation_cell"][i] == -1
            continue
        assert d["duty_factor_cell"][i] == expected_cell(results["duty_factor"][i])
        assert d["body_orientation_cell"][i] == expected_cell(results["body_orientation"][i])
        assert 0 <= d["duty_factor_cell"][i] < 5**6


def test_task_descriptors_fitness_and_scores(results):
    d = ruda.descriptors(results)
    valid = results["valid"]
    pose, initial = results["final_pose"], results["final_pose_initial_frame"]
    np.testing.assert_array_equal(d["forward_descriptor"][valid], results["duty_factor"][valid])
    np.testing.assert_array_equal(d["forward_fitness"][valid], pose[valid, 0])
    np.testing.assert_array_equal(d["forward_score"][valid], pose[valid, 0])
    np.testing.assert_array_equal(d["navigation_descriptor"][valid], initial[valid][:, [0, 1]])
    np.testing.assert_allclose(d["navigation_score"][valid],
                               np.hypot(initial[valid, 0], initial[valid, 1]))
    np.testing.assert_array_equal(d["halfroll_descriptor"][valid], pose[valid][:, [5, 3]])
    np.testing.assert_allclose(d["halfroll_fitness"][valid], -np.abs(pose[valid, 4] + np.pi / 2))
    assert (d["navigation_fitness"][valid] <= 0).all()
    for key in ["forward_descriptor", "forward_fitness", "navigation_score", "halfroll_fitness"]:
        assert np.isnan(d[key][~valid]).all()


def test_task_scores_of_the_valid_results(results):
    s = ruda.task_scores(results)
    valid = results["valid"]
    assert s["elites"] == valid.sum()
    assert s["forward"]["task_score"] == results["final_pose"][valid, 0].max()
    assert s["forward"]["container_score"] == pytest.approx(results["final_pose"][valid, 0].mean())
    cells = ruda.descriptors(results)["navigation_cell"]
    assert s["navigation"]["container_score"] == len(set(cells[cells >= 0]))
    assert s["navigation"]["task_score"] <= 0


def test_missing_field_names_it(results):
    partial = {k: v for k, v in results.items() if k != "duty_factor"}
    with pytest.raises(KeyError, match="duty_factor"):
        ruda.descriptors(partial)


def test_wrong_shape_names_the_field(results):
    bad = dict(results, body_orientation=results["body_orientation"][:, :5])
    with pytest.raises(ValueError, match=r"results\['body_orientation'\] must have shape"):
        ruda.descriptors(bad)


def test_not_a_mapping():
    with pytest.raises(TypeError, match="mapping of arrays"):
        ruda.descriptors(3)


def test_variants_table():
    # the paper's Table 3, from the QD core's own table
    v = ruda.variants()
    assert list(v) == ["ruda", "aurora", "rmes", "mes", "hc"]
    assert v["ruda"] == {"descriptor": "learned", "fitness": False, "relevance": True}
    assert v["aurora"] == {"descriptor": "learned", "fitness": True, "relevance": False}
    assert v["rmes"] == {"descriptor": "mean_streams", "fitness": False, "relevance": True}
    assert v["mes"] == {"descriptor": "mean_streams", "fitness": True, "relevance": False}
    assert v["hc"] == {"descriptor": "hand_coded", "fitness": True, "relevance": False}
