"""olley.evaluate, vehicle_default, study_init against the CLI's output for the same input."""

import json
import os
import re
import subprocess

import pytest

import olley
from conftest import cli


def test_evaluate_is_the_object_olley_evaluate_prints(olley_bin):
    got = olley.evaluate()
    assert got == json.loads(cli(olley_bin, "evaluate"))
    assert got["valid"] is True
    assert got["metrics"]["weighted_rms_acc"]["value"] > 0.0


def test_time_mode_and_speed_match_the_cli(olley_bin):
    got = olley.evaluate(mode="time", speed_kmh=60.0)
    assert got == json.loads(cli(olley_bin, "evaluate", "--mode", "time", "--speed", "60"))


def test_vehicle_as_default_dict_or_path_is_the_same_car(tmp_path):
    v = olley.vehicle_default()
    p = tmp_path / "car.json"
    p.write_text(json.dumps(v))
    ref = olley.evaluate("default")
    assert olley.evaluate(v) == ref
    assert olley.evaluate(str(p)) == ref
    assert olley.evaluate(p) == ref


def test_full_options_replace_mode_and_speed():
    # The options `olley evaluate --mode linear --speed 80` uses, spelt out (speed in m/s).
    ref = olley.evaluate(mode="linear", speed_kmh=80.0)
    assert olley.evaluate(options={"mode": "linear", "speed": 80.0 / 3.6}) == ref
    slower = olley.evaluate(options={"mode": "linear", "speed": 60.0 / 3.6}, mode="time", speed_kmh=200.0)
    assert slower == olley.evaluate(speed_kmh=60.0)


def test_defaults_match_the_cli(olley_bin):
    assert olley.vehicle_default() == json.loads(cli(olley_bin, "vehicle", "default"))
    assert olley.study_init() == json.loads(cli(olley_bin, "study", "init"))
    assert olley.study_init(quick=True) == json.loads(cli(olley_bin, "study", "init", "--quick"))


def test_bad_input_names_the_field():
    with pytest.raises(ValueError, match="mode"):
        olley.evaluate(mode="fast")
    with pytest.raises(ValueError, match="speed_kmh"):
        olley.evaluate(speed_kmh=1000.0)
    with pytest.raises(ValueError, match="options"):
        olley.evaluate(options={"mode": "linear", "surprise": 1})
    v = olley.vehicle_default()
    v["body"]["mass"] = "heavy"
    with pytest.raises(ValueError, match="vehicle"):
        olley.evaluate(v)
    with pytest.raises(TypeError, match="vehicle"):
        olley.evaluate(42)


def _tir(**keys):
    """The shipped default tyre's .tir text with `keys` set: replaced where the file has them
    (a repeated key's last value would win), else added to its [MODEL] section."""
    path = os.path.join(os.path.dirname(__file__), "..", "..", "crate", "core", "data", "tyres", "mf61_205_55r16.tir")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    for k, v in keys.items():
        text, n = re.subn(rf"(?m)^{k}\s*=.*$", f"{k} = {v}", text, count=1)
        if n == 0:
            text = text.replace("[MODEL]", f"[MODEL]\n{k} = {v}", 1)
    return text


def test_a_vehicle_file_that_fails_validation_raises_as_the_cli_exits_2(olley_bin, tmp_path):
    cases = []
    v = olley.vehicle_default()
    v["body"]["mass"] = -1.0
    cases.append(("body.mass", v))
    v = olley.vehicle_default()
    v["rear"]["wheel"]["tyre"]["model"]["tir"] = "builtin:no_such_tyre"
    cases.append(("rear.wheel.tyre.model.tir", v))
    v = olley.vehicle_default()
    v["front"]["wheel"]["tyre"]["model"]["tir"] = _tir(FITTYP=99)
    cases.append(("front.wheel.tyre", v))
    v = olley.vehicle_default()
    v["version"] = 2
    cases.append(("version", v))
    for field, v in cases:
        with pytest.raises(ValueError, match=re.escape(f"vehicle: {field}")):
            olley.evaluate(v)
        # The CLI refuses the same file outright: exit 2, one line naming the field.
        p = tmp_path / "bad.json"
        p.write_text(json.dumps(v))
        with pytest.raises(ValueError, match=re.escape(field)):
            olley.evaluate(str(p))
        r = subprocess.run([olley_bin, "evaluate", "--vehicle", str(p)], capture_output=True, text=True)
        assert r.returncode == 2 and field in r.stderr and r.stdout == "", (field, r.stderr)


def test_a_well_formed_design_that_fails_physically_stays_valid_false():
    # The default car lifts a rear wheel on the class C ride road above about 85 km/h.
    got = olley.evaluate(speed_kmh=150.0)
    assert got["valid"] is False and "wheel lift" in got["reason"]
    # A study's request carries a design of the study: its failures are the reason, as in-process.
    v = olley.vehicle_default()
    v["body"]["mass"] = -1.0
    opts = olley.StudyRun(olley.study_init(quick=True)).ask()[0]["options"]
    got = olley.evaluate(v, options=opts)
    assert got["valid"] is False and "body.mass" in got["reason"]
