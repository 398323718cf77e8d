"""read_log and holds_from_log against gravcomp-log csv and gravcomp-log holds on a log recorded
here: gravcomp-hub on loopback, lcm-logger, gravcomp-controller --target identify and a lockstep
gravcomp-plant (real processes, tcpq://127.0.0.1, never UDP multicast)."""

import csv
import math
import os
import select
import shutil
import signal
import struct
import subprocess
import time

import numpy as np
import pytest

import gravcomp
from conftest import run_tool, tool

pytestmark = pytest.mark.skipif(not gravcomp.has_lcm, reason="this gravcomp was built without LCM (no log reader)")

LCM_LOGGER = "/usr/bin/lcm-logger" if os.path.exists("/usr/bin/lcm-logger") else shutil.which("lcm-logger")


def _line_with(stream, needle, timeout):
    """Reads the pipe `stream` (unbuffered: select sees every byte) until a line holds `needle`;
    that line, or None at the timeout or the end."""
    end, seen = time.monotonic() + timeout, b""
    while time.monotonic() < end:
        ready, _, _ = select.select([stream], [], [], max(0.0, end - time.monotonic()))
        if not ready:
            break
        chunk = os.read(stream.fileno(), 4096)
        if not chunk:
            break
        seen += chunk
        for line in seen.decode(errors="replace").splitlines():
            if needle in line:
                return line
    return None


def _stop(process, sig=signal.SIGINT, timeout=10):
    """Stops a process this test started: `sig`, then SIGKILL if it is still there."""
    if process.poll() is None:
        process.send_signal(sig)
        try:
            process.wait(timeout)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture(scope="module")
def recorded_log(tmp_path_factory):
    """A 6 s identification run of the apps, logged by lcm-logger (about 10 s to record)."""
    hub_exe, controller_exe, plant_exe = tool("gravcomp-hub"), tool("gravcomp-controller"), tool("gravcomp-plant")
    tool("gravcomp-log")
    if not LCM_LOGGER:
        pytest.skip("lcm-logger was not found (liblcm-bin): nothing records a log")
    path = tmp_path_factory.mktemp("log") / "run.lcmlog"
    started = []
    try:
        hub = subprocess.Popen([hub_exe, "--port", "0", "--verbose"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, bufsize=0)
        started.append(hub)
        listening = _line_with(hub.stdout, "listening on", 10)
        assert listening, "gravcomp-hub did not start"
        url = "tcpq://" + listening.split("listening on")[1].strip()
        logger = subprocess.Popen([LCM_LOGGER, "--lcm-url=" + url, "-f", "-q", str(path)],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        started.append(logger)
        assert _line_with(hub.stderr, "subscribed", 10), "lcm-logger did not subscribe"
        controller = subprocess.Popen([controller_exe, "--lcm-url", url, "--target", "identify", "--poses", "2"],
                                      stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, bufsize=0)
        started.append(controller)
        assert _line_with(controller.stdout, "gravcomp-controller:", 20), "gravcomp-controller did not start"
        plant = subprocess.run([plant_exe, "--lcm-url", url, "--lockstep", "--wait-limit", "20", "--duration", "6"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=120)
        assert plant.returncode == 0, plant.stderr
    finally:
        for process in reversed(started):  # the controller, the logger (it writes its file whole), the hub
            _stop(process)
    return str(path)


def _csv_tables(log, directory):
    run_tool("gravcomp-log", "csv", log, directory)
    tables = {}
    for name in os.listdir(directory):
        with open(os.path.join(directory, name), newline="") as file:
            rows = list(csv.reader(file))
        tables[name[:-len(".csv")]] = rows
    return tables


def test_read_log_gives_the_numbers_gravcomp_log_csv_writes(recorded_log, tmp_path):
    log = gravcomp.read_log(recorded_log)
    tables = _csv_tables(recorded_log, tmp_path / "csv")
    assert sorted(log) == sorted(channel for channel, rows in tables.items() if len(rows) > 1)
    for channel in ("GRAVCOMP_JOINT_STATE", "GRAVCOMP_ACCEL", "GRAVCOMP_GYRO", "GRAVCOMP_COMMAND", "GRAVCOMP_STATUS",
                    "GRAVCOMP_TRUTH", "GRAVCOMP_DESCRIPTION"):
        assert channel in log, channel
    assert log.warnings == [] and log.types["GRAVCOMP_ACCEL"] == "lcmt_accelerometer"
    for channel, array in log.items():
        header, rows = tables[channel][0], tables[channel][1:]
        assert [name for name in array.dtype.names if name != "timestamp"] == header, channel
        assert len(array) == len(rows), channel
        for name in header:
            column = array[name]
            cells = [row[header.index(name)] for row in rows]
            if name == "t":
                assert ["%.6f" % v for v in column] == cells, channel
            elif column.dtype == np.int64:
                assert column.tolist() == [int(c) for c in cells], (channel, name)
            elif column.dtype == np.float64:
                assert [math.isnan(v) for v in column] == [c == "" for c in cells], (channel, name)
                assert [v for v in column.tolist() if not math.isnan(v)] == [float(c) for c in cells if c != ""], (channel, name)
            else:
                assert column.tolist() == cells, (channel, name)  # csv.reader took the quotes off
    states = log["GRAVCOMP_JOINT_STATE"]
    assert (states["num_joints"] == 3).all() and (np.diff(states["utime"]) >= 0).all()  # a lockstep plant may send a state again
    assert (np.diff(states["timestamp"]) >= 0).all() and states["t"][0] >= 0
    assert log["GRAVCOMP_DESCRIPTION"]["joint_name_0"][0] == "shoulder"


def _cli_holds(log, tmp_path, *options):
    result = run_tool("gravcomp-log", "holds", log, *options, check=False)
    path = tmp_path / "cli_holds.csv"
    path.write_text(result.stdout)
    return result, str(path)


@pytest.mark.parametrize("options, keywords", [
    ((), {}),
    (("--torque", "command", "--settle", "0.3"), {"torque": "command", "settle": 0.3}),
    (("--max-velocity", "0.02", "--trim-end", "0.2", "--min-duration", "0.4", "--joint-names", "a,b,c"),
     {"max_velocity": 0.02, "trim_end": 0.2, "min_duration": 0.4, "joint_names": ["a", "b", "c"]}),
])
def test_holds_from_log_are_gravcomp_log_holds(recorded_log, tmp_path, options, keywords):
    result, path = _cli_holds(recorded_log, tmp_path, *options)
    assert result.returncode == 0, result.stderr
    expected = gravcomp.read_holds(path)
    holds = gravcomp.holds_from_log(recorded_log, **keywords)
    assert holds["names"] == expected["names"]
    assert len(holds["q"]) >= 1
    for key in ("q", "tau", "f", "folded_q"):
        assert np.array_equal(holds[key], expected[key]), key
    assert holds["folded_names"] == expected["folded_names"]
    assert holds["source"] == "holds of " + recorded_log


def test_holds_from_log_refuses_what_the_command_refuses(recorded_log, tmp_path):
    result, _ = _cli_holds(recorded_log, tmp_path, "--min-duration", "100")
    assert result.returncode == 1
    with pytest.raises(gravcomp.Error, match=r"^holds_from_log: 0 holds from \d+ joint states"):
        gravcomp.holds_from_log(recorded_log, min_duration=100)
    with pytest.raises(ValueError, match="--settle takes a number from 0 to 1e6, got '-1.0'"):
        gravcomp.holds_from_log(recorded_log, settle=-1)
    with pytest.raises(ValueError, match="--max-rate takes a number"):
        gravcomp.holds_from_log(recorded_log, max_rate=float("nan"))
    with pytest.raises(ValueError, match="--torque takes state or command"):
        gravcomp.holds_from_log(recorded_log, torque="wished")
    with pytest.raises(gravcomp.Error, match="joint names do not match"):
        gravcomp.holds_from_log(recorded_log, joint_names=["a", "b"])
    with pytest.raises(gravcomp.Error, match="cannot open the log"):
        gravcomp.holds_from_log(tmp_path / "missing.lcmlog")


def _event_start_after(data, offset):
    """Where the first event at or after `offset` starts (LCM's framing: magic, event number,
    timestamp, channel length, data length, then the channel and the data)."""
    at = 0
    while at < offset:
        _, _, _, channel_length, data_length = struct.unpack(">IqqII", data[at:at + 28])
        at += 28 + channel_length + data_length
    return at


def test_read_log_refuses_what_is_no_log_and_reports_a_cut_one(recorded_log, tmp_path):
    with pytest.raises(gravcomp.Error, match="^read_log: cannot open the log"):
        gravcomp.read_log(tmp_path / "missing.lcmlog")
    text = tmp_path / "notes.txt"
    text.write_text("not a log\n")
    with pytest.raises(gravcomp.Error, match="is not an LCM log"):
        gravcomp.read_log(text)
    whole = gravcomp.read_log(recorded_log)
    cut = tmp_path / "cut.lcmlog"
    data = open(recorded_log, "rb").read()
    cut.write_bytes(data[:_event_start_after(data, len(data) // 2) + 30])  # inside that event's header or channel
    log = gravcomp.read_log(cut)
    assert len(log.warnings) == 1 and "partial event" in log.warnings[0]
    states, all_states = log["GRAVCOMP_JOINT_STATE"], whole["GRAVCOMP_JOINT_STATE"]
    assert 0 < len(states) < len(all_states)
    assert np.array_equal(states["position_0"], all_states["position_0"][:len(states)])
