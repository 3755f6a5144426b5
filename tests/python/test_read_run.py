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
