"""fuzzy-vfh and fuzzy-vfh+ share the paper's parameters through ``PaperParams``.

fuzzy-vfh's recorded parameters and ``params_hash`` must stay what they were before the
base class existed (the hashes below were computed at b98883b, before the change), so its
published rows stay comparable; fuzzy-vfh+ records every paper field, in the same order.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from benchmarks.expansion import params_hash
from controllers import fuzzy_vfh, fuzzy_vfh_plus
from controllers._fuzzy_vfh_common import PaperParams
from navsim.registry import controller_params, make_controller

PAPER = [f.name for f in dataclasses.fields(PaperParams)]
#: fuzzy-vfh's recorded parameters with the defaults (scan perception), as before.
RECORDED = {
    "perception": "scan",
    "selection": "orientation",
    "speed": None,
    "sensor_range": None,
    "circle_diameter": None,
    "robot_radius": None,
    "width_margin": 1.0,
    "mf_small": math.pi / 6,
    "mf_medium": math.pi / 3,
    "mf_large": math.pi / 2,
    "mf_sigma": None,
    "w_big": None,
    "w_zero": 0.0,
}


@pytest.mark.parametrize(
    ("params", "digest"),
    [
        ({}, "6f26e496aef78004"),
        ({"perception": "discs"}, "5809a07b44a75356"),
        ({"tie_break": "left", "sense_all_of_c": "true", "width_margin": "0"}, "c708a8314f9e0379"),
    ],
)
def test_fuzzy_vfh_records_and_hashes_what_it_did_before(params, digest):
    recorded = controller_params(make_controller("fuzzy-vfh", **params))
    expected = {**RECORDED, "perception": params.get("perception", "scan")}
    if "tie_break" in params:  # a choice set away from its default is recorded
        expected.update(width_margin=0.0, tie_break="left", sense_all_of_c=True)
    assert list(recorded.items()) == list(expected.items())
    assert params_hash(recorded) == digest


def test_both_controllers_take_the_paper_fields_from_the_base_in_order():
    for module in (fuzzy_vfh, fuzzy_vfh_plus):
        assert issubclass(module.Params, PaperParams)
        names = [f.name for f in dataclasses.fields(module.Params)]
        assert names[: len(PAPER)] == PAPER
        defaults = module.Params()
        for name in PAPER:
            assert getattr(defaults, name) == getattr(PaperParams(), name)
    recorded = list(controller_params(make_controller("fuzzy-vfh+")))
    assert recorded[: len(PAPER)] == PAPER  # fuzzy-vfh+ records every paper field
    assert len(PAPER) == 15


@pytest.mark.parametrize("cls", [fuzzy_vfh.Params, fuzzy_vfh_plus.Params])
@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"mf_small": 1.0, "mf_medium": 0.5}, "mf_small < mf_medium"),
        ({"speed": 0.0}, "speed must be positive"),
        ({"width_margin": -1.0}, "width_margin must be >= 0"),
        ({"tie_break": "middle"}, "tie_break must be one of"),
    ],
)
def test_both_reject_the_same_bad_paper_values(cls, kwargs, message):
    with pytest.raises(ValueError, match=message):
        cls(**kwargs)
