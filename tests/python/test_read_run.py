"""aiauv.read_run against h5py's reading of the same file, and its errors."""
import os
import shutil

import h5py
import numpy as np
import pytest

import aiauv


def h5py_datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                data = obj.asstr()[()] if h5py.check_string_dtype(obj.dtype) else obj[()]
                out["/" + name] = np.asarray(data)
        f.visititems(visit)
    return out


def test_every_dataset_equals_h5py_bit_for_bit(smc_run):
    run = aiauv.read_run(smc_run)
    expected = h5py_datasets(smc_run)
    assert sorted(run.datasets) == sorted(expected)
    for path, want in expected.items():
        got = run[path].data
        assert got.shape == want.shape, path
        if want.dtype.kind == "f":
            assert got.dtype == np.float64, path
            assert np.array_equal(got.view(np.uint64), want.astype(np.float64).view(np.uint64)), path
        elif want.dtype.kind in "iu":
            assert got.dtype == np.int64 and np.array_equal(got, want), path
        else:
            assert list(got.reshape(-1)) == list(want.reshape(-1)), path


def test_attributes_equal_h5py(smc_run):
    run = aiauv.read_run(smc_run)
    with h5py.File(smc_run, "r") as f:
        for key, value in f.attrs.items():
            value = value.decode() if isinstance(value, bytes) else value
            assert run.attrs[key] == value, key
        group = f["/tasks/front_orientation"].attrs
        assert run.groups["/tasks/front_orientation"]["component_names"] == list(group["component_names"])
        assert run["/time"].units == f["/time"].attrs["units"] == "s"
    assert run.status == "completed" and run.status_message == ""
    assert run.time[0] == 0.0 and run.time[-1] == 2.0 and run.time.shape == (41,)
    assert run.provenance["scenario_name"] == "fig2_smc"
    assert run.provenance["overrides"][0] == "duration_s=2"
    assert run.provenance["robot_file"].startswith("name:") or "links" in run.provenance["robot_file"]


def test_component_names_and_units(smc_run):
    run = aiauv.read_run(smc_run)
    assert run.tasks == ["centre_pose", "front_orientation", "back_orientation"]
    e = run["/tasks/centre_pose/error"]
    assert e.component_names == ["x", "y", "z", "roll", "pitch", "yaw"]
    assert e.component_units == ["m", "m", "m", "rad", "rad", "rad"]
    assert e.units == "m, m, m, rad, rad, rad"
    rate = run["tasks/front_orientation/reference_rate"]
    assert rate.component_names == ["pitch", "yaw"] and rate.component_units == ["rad/s", "rad/s"]
    thrust = run["/actuators/thrust"]
    assert thrust.component_names == list(run["/model/thruster_names"].data)
    assert thrust.component_units == ["N"] * 7
    joints = list(run["/model/joint_names"].data)
    tau = run["/control/tau_applied"]
    assert tau.component_names == ["X", "Y", "Z", "K", "M", "N"] + joints
    assert tau.component_units == ["N"] * 3 + ["N m"] * 11
    v = run["/velocity"]
    assert v.component_names[:6] == ["u", "v", "w", "p", "q", "r"]
    assert v.component_units == ["m/s"] * 3 + ["rad/s"] * 11
    assert run["/base/quaternion"].component_names == ["w", "x", "y", "z"]
    assert run["/kinematics/task_sigma_min"].component_names == run.tasks
    assert run["/time"].component_names is None
    assert "/links/position" not in run  # output.links: false


def test_status_of_a_failed_run(failed_run):
    run = aiauv.read_run(failed_run)
    assert run.status == "failed"
    assert run.status_message.startswith("divergence guard")
    assert run.attrs["end_time_s"] < 2.0
    assert run.time.shape[0] == run.attrs["samples"]


def test_a_missing_file_is_named(tmp_path):
    path = str(tmp_path / "nope.h5")
    with pytest.raises(aiauv.MissingRunFileError) as e:
        aiauv.read_run(path)
    assert isinstance(e.value, aiauv.RunFileError) and isinstance(e.value, FileNotFoundError)
    assert str(e.value) == f"{path}: no such file" and e.value.path == path
    with pytest.raises(aiauv.MissingRunFileError):
        aiauv.summary(path)


def test_a_text_file_is_not_hdf5(tmp_path):
    path = tmp_path / "run.h5"
    path.write_text("not HDF5\n")
    with pytest.raises(aiauv.NotHdf5Error, match=f"^{path}: not an HDF5 file$"):
        aiauv.read_run(path)
    with pytest.raises(aiauv.NotHdf5Error):
        aiauv.read_run(tmp_path)  # a directory


def test_an_hdf5_file_that_is_not_a_run(tmp_path):
    path = str(tmp_path / "other.h5")
    with h5py.File(path, "w") as f:
        f["/x"] = np.arange(3.0)
    with pytest.raises(aiauv.NotARunError, match="no /time dataset") as e:
        aiauv.read_run(path)
    assert e.value.path == path and str(e.value).startswith(path + ": ")
    with pytest.raises(aiauv.RunFileError, match=f"^{path}: not a run output \\(no /time dataset\\)$"):
        aiauv.summary(path)  # as `aiauv-sim summary` says it
    with h5py.File(path, "a") as f:
        f["/time"] = np.arange(3.0)
    with pytest.raises(aiauv.NotARunError, match="no status attribute"):
        aiauv.read_run(path)


def test_a_truncated_run_is_a_corrupt_hdf5_file(smc_run, tmp_path):
    path = tmp_path / "cut.h5"
    data = open(smc_run, "rb").read()
    path.write_bytes(data[: len(data) // 2])
    want = f"^{path}: a truncated or corrupt HDF5 file \\(cannot open for reading\\)$"
    with pytest.raises(aiauv.CorruptHdf5Error, match=want) as e:
        aiauv.read_run(path)
    assert type(e.value) is aiauv.CorruptHdf5Error and e.value.path == str(path)
    assert not isinstance(e.value, aiauv.NotHdf5Error)
    with pytest.raises(aiauv.CorruptHdf5Error):
        aiauv.summary(path)


def test_numeric_array_attributes_are_numpy_arrays(smc_run, tmp_path):
    path = str(tmp_path / "arrays.h5")
    shutil.copyfile(smc_run, path)
    gains = np.array([0.5, 0.25, -1.0 / 3.0])
    with h5py.File(path, "a") as f:
        f.attrs["gains"] = gains
        f.attrs["counts"] = np.array([[1, 2], [3, -4]], dtype=np.int32)
        f.attrs["one_value"] = np.array([7.5])
        f["/tasks/centre_pose"].attrs["weights"] = np.arange(6.0)
        f["/time"].attrs["window_s"] = np.array([0.0, 2.0])
    run = aiauv.read_run(path)
    got = run.attrs["gains"]
    assert isinstance(got, np.ndarray) and got.dtype == np.float64 and got.shape == (3,)
    assert np.array_equal(got.view(np.uint64), gains.view(np.uint64))
    counts = run.attrs["counts"]
    assert counts.dtype == np.int64 and counts.tolist() == [[1, 2], [3, -4]]
    assert run.attrs["one_value"].shape == (1,) and run.attrs["one_value"][0] == 7.5
    assert run.groups["/tasks/centre_pose"]["weights"].tolist() == [0, 1, 2, 3, 4, 5]
    assert run["/time"].attrs["window_s"].tolist() == [0.0, 2.0]
    assert isinstance(run.attrs["rhs_evaluations"], int)  # scalars stay Python numbers
    assert aiauv.summary(path)["peak_thrust_n"] == aiauv.summary(smc_run)["peak_thrust_n"]


def test_provenance_yaml(smc_run):
    run = aiauv.read_run(smc_run)
    scenario = run.provenance_yaml("scenario")
    assert scenario["name"] == "fig2_smc" and scenario["duration_s"] == 2
    tasks = run.provenance_yaml("kinematic_control_file")["tasks"]
    assert [t["name"] for t in tasks] == run.tasks
    assert tasks[1]["components"] == ["pitch", "yaw"]
    assert run.provenance_yaml("scenario") is scenario  # parsed once
    assert run.provenance_yaml("no_such_text") is None
    with pytest.raises(TypeError, match="overrides"):
        run.provenance_yaml("overrides")  # a list, not one text


SUBSET = [("task_error", "centre_pose"), ("task_value", "front_orientation"), "tau_applied",
          "/actuators/thrust", "/control/s"]
SUBSET_PATHS = {"/tasks/centre_pose/error", "/tasks/front_orientation/value",
                "/control/tau_applied", "/actuators/thrust", "/control/s"}


def test_a_subset_is_the_full_read_of_those_datasets(smc_run):
    full = aiauv.read_run(smc_run)
    part = aiauv.read_run(smc_run, datasets=SUBSET)
    # The datasets asked for by key, by (key, task) and by path, /time and the fixed datasets
    # of /model and /provenance, and no other.
    always = {p for p in aiauv.ALWAYS_READ if p in full.datasets}
    assert "/time" in always and "/model/thruster_names" in always
    assert "/provenance/robot_file" in always
    assert sorted(part.datasets) == sorted(SUBSET_PATHS | always)
    assert part.file_datasets == full.file_datasets == tuple(sorted(full.datasets))
    for path, d in part.datasets.items():
        want = full[path]
        if d.data.dtype.kind == "f":
            assert np.array_equal(d.data.view(np.uint64), want.data.view(np.uint64)), path
        else:
            assert d.data.tolist() == want.data.tolist(), path
        assert d.data.shape == want.data.shape and d.attrs == want.attrs, path
        assert d.component_names == want.component_names, path
        assert d.component_units == want.component_units, path
    assert part["/actuators/thrust"].component_names == list(full["/model/thruster_names"].data)
    assert part.dataset("task_value", "front_orientation").component_names == ["pitch", "yaw"]
    assert part.attrs.keys() == full.attrs.keys()
    assert all(str(part.attrs[k]) == str(full.attrs[k]) for k in full.attrs)
    assert part.groups == full.groups and part.tasks == full.tasks
    assert part.provenance == full.provenance
    assert part.status == full.status and np.array_equal(part.time, full.time)


def test_a_dataset_not_read_is_a_key_error_that_says_so(smc_run):
    run = aiauv.read_run(smc_run, datasets=SUBSET)
    with pytest.raises(KeyError, match=f"^'{smc_run}: dataset /velocity was not read "):
        run["/velocity"]
    with pytest.raises(KeyError, match="dataset /tasks/back_orientation/error was not read"):
        run.dataset("task_error", "back_orientation")
    with pytest.raises(KeyError, match="dataset /actuators/thrust_command was not read"):
        run.get("actuators/thrust_command")
    # The file has them: has() and `in` answer for the file, read or not.
    assert run.has("velocity") and "/velocity" in run and "velocity" in run
    assert not run.has("link_position") and "/links/position" not in run
    with pytest.raises(KeyError, match=f"^'{smc_run}: no dataset /links/position'$"):
        run["/links/position"]  # output.links: false


def test_a_requested_dataset_the_file_lacks_is_named(smc_run):
    with pytest.raises(aiauv.RunFileError) as e:
        aiauv.read_run(smc_run, datasets=["thrust", ("task_error", "no_task")])
    assert type(e.value) is aiauv.RunFileError and e.value.path == smc_run
    assert str(e.value) == (f"{smc_run}: no dataset /tasks/no_task/error "
                            "(requested as task_error of task no_task)")
    with pytest.raises(aiauv.RunFileError, match=f"^{smc_run}: no dataset /links/position "
                                                 "\\(requested as link_position\\)$"):
        aiauv.read_run(smc_run, datasets=["link_position"])
    with pytest.raises(aiauv.RunFileError, match=f"^{smc_run}: no dataset /x/y \\(requested\\)$"):
        aiauv.read_run(smc_run, datasets=["/x/y"])
    # Optional ones are read where the file has them.
    run = aiauv.read_run(smc_run, datasets=["thrust"],
                         optional=["link_position", ("task_error", "back_orientation")])
    assert "/links/position" not in run.datasets
    assert "/tasks/back_orientation/error" in run.datasets
    # Entries that are neither keys nor paths, and a task where the layout has none.
    with pytest.raises(ValueError, match="'thrusts' is neither a dataset key"):
        aiauv.read_run(smc_run, datasets=["thrusts"])
    with pytest.raises(ValueError, match="needs a task name"):
        aiauv.read_run(smc_run, datasets=["task_error"])
    with pytest.raises(TypeError, match="not the string 'thrust'"):
        aiauv.read_run(smc_run, datasets="thrust")


def test_a_subset_read_keeps_the_file_errors(smc_run, tmp_path):
    missing = str(tmp_path / "nope.h5")
    with pytest.raises(aiauv.MissingRunFileError, match=f"^{missing}: no such file$"):
        aiauv.read_run(missing, datasets=["thrust"])
    text = tmp_path / "text.h5"
    text.write_text("not HDF5\n")
    with pytest.raises(aiauv.NotHdf5Error, match=f"^{text}: not an HDF5 file$"):
        aiauv.read_run(text, datasets=["thrust"])
    cut = tmp_path / "cut.h5"
    data = open(smc_run, "rb").read()
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(aiauv.CorruptHdf5Error):
        aiauv.read_run(cut, datasets=["thrust"])
    other = str(tmp_path / "other.h5")
    with h5py.File(other, "w") as f:
        f["/x"] = np.arange(3.0)
    with pytest.raises(aiauv.NotARunError, match="no /time dataset"):
        aiauv.read_run(other, datasets=["/x"])


def test_datasets_left_out_are_not_read_from_the_file(smc_run, tmp_path):
    # Every chunk of /velocity overwritten with bytes that do not inflate: reading it fails, so
    # a read that succeeds has not touched its chunks.
    path = str(tmp_path / "broken.h5")
    shutil.copyfile(smc_run, path)
    with h5py.File(path, "r") as f:
        d = f["/velocity"].id
        chunks = [d.get_chunk_info(i) for i in range(d.get_num_chunks())]
    with open(path, "r+b") as out:
        for chunk in chunks:
            out.seek(chunk.byte_offset)
            out.write(b"\xff" * chunk.size)
    with pytest.raises(aiauv.RunFileError, match=f"^{path}: /velocity: "):
        aiauv.read_run(path)
    run = aiauv.read_run(path, datasets=["thrust", "/control/s"])
    assert "/velocity" in run.file_datasets and "/velocity" not in run.datasets
    assert np.array_equal(run["/control/s"].data, aiauv.read_run(smc_run)["/control/s"].data)
