"""ruda.Engine: identical to `ruda eval`, strict about its input, and the GIL released."""

import json
import subprocess
import threading
import time

import numpy as np
import pytest

import ruda

THREADS = 2


@pytest.fixture(scope="module")
def engine():
    return ruda.Engine(threads=THREADS)


def eval_with_cli(ruda_binary, genomes, tmp_path):
    """`ruda eval` on the same genomes, through a genome file; returns its results."""
    path = tmp_path / "genomes.json"
    path.write_text(json.dumps({"genomes": genomes.tolist()}))
    out = tmp_path / "eval.json"
    subprocess.run(
        [ruda_binary, "eval", "--genome", str(path), "--threads", str(THREADS), "--out", str(out)],
        check=True, capture_output=True, text=True,
    )
    return json.loads(out.read_text())["results"]


def as_float(value):
    return np.nan if value is None else value  # JSON writes NaN as null


POSE_KEYS = ["x", "y", "z", "roll", "pitch", "yaw"]


def test_identical_to_ruda_eval(engine, ruda_binary, tmp_path):
    # a genome file holds only genomes within the bounds (ruda eval refuses others), so every
    # result here is valid; test_nan_genome_is_reported_invalid covers the invalid ones
    genomes = ruda.random_genomes(seed=7, count=6)
    results = engine.evaluate(genomes)
    cli = eval_with_cli(ruda_binary, genomes, tmp_path)
    assert len(cli) == len(genomes)
    for i, c in enumerate(cli):
        assert c["index"] == i
        assert results["status"][i] == c["status"]
        assert results["valid"][i] == c["valid"]
        assert results["reason"][i] == c.get("reason", "")
        for key, cli_key in [("final_pose", "final_pose"),
                             ("final_pose_initial_frame", "final_pose_initial_frame")]:
            expected = [as_float(c[cli_key][k]) for k in POSE_KEYS]
            np.testing.assert_array_equal(results[key][i], expected)
        for key in ["duty_factor", "body_orientation"]:
            np.testing.assert_array_equal(results[key][i], [as_float(v) for v in c[key]])
        for key in ["steps", "mean_contacts", "max_joint_speed", "max_joint_torque"]:
            assert results[key][i] == as_float(c[key]) or (
                np.isnan(results[key][i]) and c[key] is None)
        np.testing.assert_array_equal(
            results["streams"][i], [[as_float(v) for v in row] for row in c["streams"]])
    assert results["valid"].all()


def test_random_genomes_match_cli(ruda_binary):
    # ruda.random_genomes(seed, n) is the batch of ruda eval --random n --seed seed
    cli = json.loads(subprocess.run(
        [ruda_binary, "eval", "--random", "3", "--seed", "11", "--threads", str(THREADS)],
        check=True, capture_output=True, text=True).stdout)
    results = ruda.Engine(threads=THREADS).evaluate(ruda.random_genomes(11, 3))
    assert [r["final_pose"]["x"] for r in cli["results"]] == list(results["final_pose"][:, 0])


def test_result_shapes_and_types(engine):
    r = engine.evaluate(ruda.random_genomes(1, 3))
    n = 3
    assert r["final_pose"].shape == (n, 6) and r["final_pose"].dtype == np.float64
    assert r["final_pose_initial_frame"].shape == (n, 6)
    assert r["duty_factor"].shape == (n, 6) and r["body_orientation"].shape == (n, 6)
    assert r["streams"].shape == (n, 18, 30)
    assert r["valid"].dtype == np.bool_ and r["steps"].dtype == np.int64
    assert r["status"].shape == (n,) and r["reason"].shape == (n,)
    assert (r["steps"] > 0).all()
    assert ((r["duty_factor"] >= 0) & (r["duty_factor"] <= 1)).all()


def test_every_thread_count_gives_the_same_results():
    genomes = ruda.random_genomes(3, 5)
    one = ruda.Engine(threads=1).evaluate(genomes)
    two = ruda.Engine(threads=2).evaluate(genomes)
    for key in ["final_pose", "duty_factor", "streams", "max_joint_torque"]:
        np.testing.assert_array_equal(one[key], two[key])


def test_strided_and_contiguous_input_agree(engine):
    genomes = ruda.random_genomes(5, 4)
    fortran = np.asfortranarray(genomes)
    every_other = np.repeat(genomes, 2, axis=0)[::2]
    a = engine.evaluate(genomes)
    for view in [fortran, every_other]:
        np.testing.assert_array_equal(engine.evaluate(view)["final_pose"], a["final_pose"])


def test_nan_genome_is_reported_invalid(engine):
    genomes = ruda.random_genomes(2, 3)
    genomes[1, 0] = np.nan
    r = engine.evaluate(genomes)
    assert list(r["valid"]) == [True, False, True]
    assert r["status"][1] == "bad_genome"
    assert "NaN" in r["reason"][1] or "finite" in r["reason"][1]
    assert r["reason"][0] == "" and r["reason"][2] == ""


def test_genome_out_of_bounds_is_reported_invalid(engine):
    genomes = ruda.random_genomes(2, 2)
    genomes[0, 3] = 1.5
    r = engine.evaluate(genomes)
    assert list(r["valid"]) == [False, True] and r["status"][0] == "bad_genome"
    assert "1.5" in r["reason"][0]


def test_empty_batch(engine):
    r = engine.evaluate(np.zeros((0, ruda.GENOME_SIZE)))
    assert r["final_pose"].shape == (0, 6) and r["streams"].shape == (0, 18, 30)
    assert r["status"].shape == (0,)


@pytest.mark.parametrize("bad", [np.zeros((2, 308), np.float32), np.zeros((2, 308), np.int64)])
def test_wrong_dtype_raises_type_error(engine, bad):
    with pytest.raises(TypeError, match=r"float64 with shape \(N, 308\).*astype"):
        engine.evaluate(bad)


def test_not_an_array_raises_type_error(engine):
    with pytest.raises(TypeError, match="numpy.ndarray.*not list"):
        engine.evaluate([[0.0] * 308])


@pytest.mark.parametrize("shape, shown", [((308,), r"\(308,\)"), ((2, 307), r"\(2, 307\)"),
                                          ((1, 2, 308), r"\(1, 2, 308\)")])
def test_wrong_shape_raises_value_error(engine, shape, shown):
    with pytest.raises(ValueError, match=r"shape \(N, 308\), not " + shown):
        engine.evaluate(np.zeros(shape))


def test_missing_model_raises_the_cli_message(ruda_binary, tmp_path):
    missing = str(tmp_path / "no-such-model.xml")
    cli = subprocess.run([ruda_binary, "eval", "--random", "1", "--model", missing],
                         capture_output=True, text=True)
    assert cli.returncode != 0
    message = cli.stderr.strip().splitlines()[-1]
    assert message.startswith("ruda: error: ")
    with pytest.raises(RuntimeError) as e:
        ruda.Engine(model_path=missing)
    assert str(e.value) == message[len("ruda: error: "):]


def test_threads_out_of_range():
    with pytest.raises(ValueError, match=r"threads must be within \[0, 1024\]"):
        ruda.Engine(threads=-1)


def test_engine_properties(engine):
    assert engine.threads == THREADS
    assert engine.model_path.endswith("hexapod.xml")
    assert engine.timestep > 0
    assert ruda.mujoco_version().startswith("2.2")


def test_gil_released_while_a_batch_runs(engine):
    # a second Python thread ticks every millisecond; had evaluate kept the GIL, no tick could
    # fall in the middle of the batch
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    while not ticks:
        time.sleep(0.001)
    t0 = time.perf_counter()
    # long enough to tell at the servo step's speed: about 0.2 s on 2 threads
    engine.evaluate(ruda.random_genomes(9, 16 * THREADS))
    t1 = time.perf_counter()
    stop.set()
    t.join()
    middle = [x for x in ticks if t0 + 0.25 * (t1 - t0) < x < t0 + 0.75 * (t1 - t0)]
    assert t1 - t0 > 0.05, "the batch was too short to tell"
    assert len(middle) >= 10, f"{len(middle)} ticks in the middle of a {t1 - t0:.2f} s batch"
