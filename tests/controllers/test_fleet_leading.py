"""How a fleet's leaders and solo trucks drive behind traffic (controllers.fleet), without SUMO:
the observation their controller gets behind a vehicle that pulls away, on a free road with its
virtual vehicle, and at a cut-in; and the Eco-NMPC's band moved by a gap offset."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from controllers.eco_nmpc import EcoNmpcLeader
from controllers.fleet import FleetTruckControl
from controllers.interface import Observation
from controllers.params import FormationParams
from controllers.platoon import PlatoonParams, TruckMeasurement
from controllers.predictors import AheadState

PARAMS = PlatoonParams()
UNCONNECTED = PARAMS.unconnected


def kept_gap_m(speed_mps: float) -> float:
    """The unconnected policy's gap at ``speed_mps`` [m]."""
    return UNCONNECTED.standstill_gap_m + UNCONNECTED.time_gap_s * speed_mps


KEPT_GAP_M = kept_gap_m(24.0)


def _control(strategy: str = "eco", **formation) -> FleetTruckControl:
    params = replace(PARAMS, formation=replace(PARAMS.formation, **formation))
    return FleetTruckControl(params, None, None, strategy)


def _behind(gap_m: float, ahead_mps: float, own_mps: float = 24.0, ahead_id: str = "car"):
    return TruckMeasurement(gap_m, own_mps, 0.0, ahead_mps, connected=False, ahead_id=ahead_id)


def _observe(control: FleetTruckControl, time_s: float, m: TruckMeasurement) -> Observation:
    return control._free_observation(time_s, m, AheadState(time_s, m.predecessor_speed_mps))


def test_the_defaults_this_file_assumes():
    assert FormationParams().free_road_speed_mps == 25.0
    assert KEPT_GAP_M > 25.0


def test_a_vehicle_pulling_away_from_beyond_the_kept_gap_is_a_free_road():
    control = _control()
    free = _observe(control, 0.0, _behind(KEPT_GAP_M + 1.0, 27.0))
    assert free.predecessor_speed_mps == 25.0  # the free-road speed, not the car's 27
    assert free.safe_gap is None
    # Slower than the free-road speed, or nearer than the kept gap: followed as a vehicle.
    for m in (_behind(KEPT_GAP_M + 1.0, 24.0), _behind(KEPT_GAP_M - 1.0, 27.0)):
        seen = _observe(_control(), 0.0, m)
        assert seen.predecessor_speed_mps == m.predecessor_speed_mps
    off = _observe(_control(free_road_when_pulling_away=False), 0.0, _behind(80.0, 27.0))
    assert off.predecessor_speed_mps == 27.0


def test_the_free_roads_virtual_vehicle_drives_on_and_draws_a_slow_truck_back():
    control = _control()
    eco = PARAMS.eco_leader()
    band = eco.gap_max_m - eco.gap_min_m
    nothing = TruckMeasurement(np.nan, 23.0, 0.0, np.nan, connected=False)
    gaps = [_observe(control, float(t), nothing).gap_m for t in range(4)]
    kept = kept_gap_m(23.0)
    # Starts in the middle of the band; 2 m/s slower than the virtual vehicle: 2 m more a second.
    assert gaps[0] == pytest.approx(kept + 0.5 * band)
    assert np.diff(gaps) == pytest.approx([2.0, 2.0, 2.0])
    # Never beyond the band's end.
    later = [_observe(control, float(t), nothing).gap_m for t in range(4, 60)]
    assert max(later) == pytest.approx(kept + band)
    fixed = _control(free_road_virtual_vehicle_moves=False)
    assert {_observe(fixed, float(t), nothing).gap_m for t in range(3)} == {kept + 0.5 * band}


def test_eco_traffic_s_virtual_vehicle_lives_in_its_band_that_widens_with_the_speed():
    control = _control("eco-traffic")
    design = control._free.params
    assert isinstance(control._free, EcoNmpcLeader) and design.band_time_gap_s > 0
    nothing = TruckMeasurement(np.nan, 20.0, 0.0, np.nan, connected=False)
    band = design.gap_max_m - design.gap_min_m + design.band_time_gap_s * 20.0
    assert _observe(control, 0.0, nothing).gap_m == pytest.approx(kept_gap_m(20.0) + 0.5 * band)


def test_a_cut_in_nearer_than_the_kept_gap_is_opened_as_a_ramp():
    control = _control()
    ramp = PARAMS.v2v.gap_ramp_mps
    offsets = [
        _observe(control, float(t), _behind(20.0, 24.0, ahead_id="cut")).gap_offset_m
        for t in range(3)
    ]
    assert offsets[0] == pytest.approx(20.0 - KEPT_GAP_M)
    assert np.diff(offsets) == pytest.approx([ramp, ramp])
    # Another vehicle ahead starts again from the gap it has; one beyond the kept gap: none.
    assert _observe(control, 3.0, _behind(30.0, 24.0, ahead_id="next")).gap_offset_m == (
        pytest.approx(30.0 - KEPT_GAP_M)
    )
    assert _observe(control, 4.0, _behind(80.0, 24.0, ahead_id="far")).gap_offset_m == 0.0
    off = _control(leader_cut_in_ramp=False)
    assert _observe(off, 0.0, _behind(20.0, 24.0, ahead_id="cut")).gap_offset_m == 0.0


def test_the_eco_nmpc_brakes_less_for_a_cut_in_whose_gap_it_ramps():
    # 20 m behind a car at the truck's speed, well inside the kept gap: without the offset the
    # plan brakes to open the time gap now; with it the band starts where the gap is.
    def command(offset_m: float) -> float:
        leader = EcoNmpcLeader(
            PARAMS.eco_leader(), PARAMS.vehicle, PARAMS.fuel, unconnected=PARAMS.unconnected
        )
        observation = Observation(
            gap_m=20.0,
            speed_mps=24.0,
            accel_mps2=0.0,
            predecessor_speed_mps=24.0,
            preview_speed_mps=np.full(PARAMS.preview_steps + 1, 24.0),
            connected=False,
            gap_offset_m=offset_m,
        )
        return leader.step(observation).u_mps2

    braking, ramped = command(0.0), command(20.0 - KEPT_GAP_M)
    assert braking < -0.3
    assert ramped > braking + 0.3 and ramped > -0.3


def test_the_leader_of_a_platoon_being_caught_up_with_eases_off_its_free_road_speed():
    from controllers.fleet import FleetController
    from controllers.formation import JOINER, LEADER, SOLO, Role

    ease = 1.5
    params = replace(PARAMS, formation=replace(PARAMS.formation, cooperative_ease_off_mps=ease))
    fleet = FleetController(params, None, "eco")
    for truck in ("a", "b", "c"):
        fleet.add(truck, None)
    nothing = TruckMeasurement(np.nan, 24.0, 0.0, np.nan, connected=False)
    behind = TruckMeasurement(120.0, 24.0, 0.0, 24.0, True, ahead_id="a")
    roles = {
        "a": Role(SOLO, 0, 0, 1, None),
        "b": Role(JOINER, 1, 0, 1, "a"),
        "c": Role(LEADER, 2, 0, 2, None),
    }
    fleet.step(0.0, {"a": nothing, "b": behind, "c": nothing}, roles)
    assert fleet.trucks["a"].easing_off and not fleet.trucks["c"].easing_off
    assert fleet.trucks["a"]._free_speed_mps(nothing) == pytest.approx(25.0 - ease)
    assert fleet.trucks["c"]._free_speed_mps(nothing) == 25.0
    roles["b"] = Role(SOLO, 1, 0, 1, None)  # the catch-up is over
    fleet.step(1.0, {"a": nothing, "b": behind, "c": nothing}, roles)
    assert not fleet.trucks["a"].easing_off
