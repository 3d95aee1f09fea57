"""Tests for floorbot.control.localization (the particle filter of Section 2.5.2)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest
from scipy import optimize, stats
from scipy.special import i0e

from floorbot.control.localization import (
    LocalizationParams,
    NodeObservation,
    ParticleFilter,
    circular_mean,
    pair_log_likelihoods,
    pair_log_likelihoods_reference,
)
from floorbot.control.odometry import MotionIncrement, Odometry, apply_motion
from floorbot.errors import InputError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.vision.minwarp import RelativePose

TRACK = 0.309
TPM = 2048 / (2 * math.pi * 0.035)


# ---------------------------------------------------------------------- a synthetic meander
def meander_wheel_travel(
    n_lanes: int = 5, lane_m: float = 1.5, spacing_m: float = 0.3
) -> np.ndarray:
    """(C, 2) true wheel travel per cycle: lanes at 0.25 m/s, 90° turns on the spot at 45°/s."""
    v, w = 0.025, math.radians(4.5)
    cmds: list[tuple[float, float]] = []

    def turn(angle: float) -> None:
        s = math.copysign(w * TRACK / 2, angle)
        cmds.extend([(-s, s)] * round(abs(angle) / w))

    for k in range(n_lanes):
        cmds.extend([(v, v)] * round(lane_m / v))
        side = 1.0 if k % 2 == 0 else -1.0
        turn(side * math.pi / 2)
        cmds.extend([(v, v)] * round(spacing_m / v))
        turn(side * math.pi / 2)
    return np.array(cmds)


@dataclass
class Run:
    errors_m: np.ndarray  # filter position error per cycle
    dead_reckoning_errors_m: np.ndarray  # odometry-only position error per cycle
    accepted: int
    observations: int
    filter: ParticleFilter


def run_meander(
    seed: int,
    outlier_fraction: float,
    params: LocalizationParams | None = None,
    slip: tuple[float, float] = (0.01, 0.0),
    outlier_window_rad: float = math.pi,
    error_draw: Callable[[np.random.Generator], tuple[float, float]] | None = None,
    every: int = 2,
) -> Run:
    """Drive the meander with noisy, slipping encoders; create a node every 10 cm (estimated);
    every other cycle correct against up to three nodes 20-60 cm away in directions at least
    60° apart, with the true relative pose plus Gaussian noise (bearing 2°, orientation 0.7°)
    or, with probability ``outlier_fraction``, a wild estimate: uniform within
    ``outlier_window_rad`` of the truth in each angle (the whole circle by default). ``error_draw``
    replaces both: ``rng -> (bearing error, orientation error)``; ``every`` is the correction
    cadence in cycles."""
    rng = np.random.default_rng(seed)
    odo = Odometry(TPM, TRACK)
    pf = ParticleFilter(params or LocalizationParams(), Pose2D(0.0, 0.0, 0.0), rng.spawn(1)[0])
    truth = np.zeros((1, 3))
    dead = np.zeros((1, 3))
    acc = np.zeros(2)
    nodes: list[tuple[Pose2D, np.ndarray, Pose2D]] = []  # true pose, particles, estimated pose
    errors, dead_errors = [], []
    n_acc = n_obs = 0
    for cycle, (dl, dr) in enumerate(meander_wheel_travel()):
        truth = apply_motion(truth, dl, dr, TRACK)
        wheels = np.array([dl, dr])
        measured = wheels * (1.0 + np.array(slip)) + 0.01 * np.abs(wheels) * rng.normal(size=2)
        ticks = np.floor(acc + measured * TPM) - np.floor(acc)
        acc += measured * TPM
        inc = odo.increment(ticks.astype(np.int64))
        pf.predict(inc)
        dead = apply_motion(dead, inc.left_m, inc.right_m, TRACK)
        est = pf.pose
        if cycle % every == 0 and nodes:
            pos = np.array([n[2].xy for n in nodes])
            dist = np.hypot(*(pos - est.xy).T)
            chosen: list[tuple[int, float]] = []
            candidates = np.flatnonzero((dist > 0.2) & (dist < 0.6))
            for k in candidates[np.argsort(dist[candidates], kind="stable")]:
                direction = math.atan2(pos[k, 1] - est.y, pos[k, 0] - est.x)
                if all(abs(wrap_angle(direction - d)) > math.radians(60) for _, d in chosen):
                    chosen.append((int(k), direction))
                if len(chosen) == 3:
                    break
            obs = []
            current_true = Pose2D(*truth[0])
            for k, _ in chosen:
                t = RelativePose.from_poses(nodes[k][0], current_true)
                if error_draw is not None:
                    eb, eo = error_draw(rng)
                    m = RelativePose(
                        float(wrap_angle(t.bearing_rad + eb)),
                        float(wrap_angle(t.orientation_rad + eo)),
                    )
                elif rng.random() < outlier_fraction:
                    w = outlier_window_rad
                    m = RelativePose(
                        float(wrap_angle(t.bearing_rad + rng.uniform(-w, w))),
                        float(wrap_angle(t.orientation_rad + rng.uniform(-w, w))),
                    )
                else:
                    m = RelativePose(
                        float(wrap_angle(t.bearing_rad + rng.normal(0.0, math.radians(2.0)))),
                        float(wrap_angle(t.orientation_rad + rng.normal(0.0, math.radians(0.7)))),
                    )
                obs.append(NodeObservation(nodes[k][1], nodes[k][2], m))
            if obs:
                report = pf.correct(obs)
                n_obs += len(obs)
                n_acc += sum(report.accepted)
            est = pf.pose
        if not nodes or math.hypot(*(est.xy - nodes[-1][2].xy)) >= 0.1:
            nodes.append((Pose2D(*truth[0]), pf.particles, est))
        errors.append(math.hypot(*(est.xy - truth[0, :2])))
        dead_errors.append(math.hypot(*(dead[0, :2] - truth[0, :2])))
    return Run(np.array(errors), np.array(dead_errors), n_acc, n_obs, pf)


# ---------------------------------------------------------------------- parameters
def test_params_defaults_and_derived_values():
    p = LocalizationParams()
    assert p.n_particles == 100
    assert p.bearing_kappa == pytest.approx(1.0 / math.radians(5.0) ** 2)
    assert p.orientation_kappa == pytest.approx(1.0 / math.radians(2.0) ** 2)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_particles": 0}, "n_particles"),
        ({"wheel_noise_fraction": -0.1}, "wheel_noise_fraction"),
        ({"bearing_std_rad": 0.0}, "bearing_std_rad"),
        ({"orientation_outlier_weight": 0.0}, "orientation_outlier_weight"),
        ({"bearing_min_distance_m": 0.0}, "bearing_min_distance_m"),
        ({"gate_bearing_rad": 4.0}, "gate_bearing_rad"),
        ({"roughening_position_m": math.nan}, "roughening_position_m"),
    ],
)
def test_params_reject_bad_values(kwargs, field):
    with pytest.raises(InputError, match=field):
        LocalizationParams(**kwargs)


def test_filter_needs_a_generator_and_observations_need_clouds():
    with pytest.raises(InputError, match="rng"):
        ParticleFilter(LocalizationParams(), Pose2D(0, 0, 0), 3)  # an int is not a Generator
    with pytest.raises(InputError, match="node_particles"):
        NodeObservation(np.zeros((4, 2)), Pose2D(0, 0, 0), RelativePose(0.0, 0.0))


# ---------------------------------------------------------------------- the likelihood
def test_compiled_likelihood_equals_numpy_reference():
    rng = np.random.default_rng(4)
    p = LocalizationParams()
    cur = np.column_stack(
        [rng.normal(0.3, 0.05, 120), rng.normal(0.1, 0.05, 120), rng.normal(0.2, 0.05, 120)]
    )
    stored = rng.normal(0.0, 0.03, (80, 3))
    stored[0, :2] = cur[0, :2]  # a coincident pair: bearing uninformative, no NaN
    for m in (RelativePose(0.3, 0.2), RelativePose(-2.9, 3.1)):
        got = pair_log_likelihoods(cur, stored, m, p)
        np.testing.assert_allclose(
            got, pair_log_likelihoods_reference(cur, stored, m, p), rtol=1e-12, atol=1e-12
        )
        assert np.all(np.isfinite(got))


def test_likelihood_is_a_density_in_each_angle():
    """For one particle pair at distance d, each angle's factor integrates to 1 over the circle."""
    p = LocalizationParams()
    node = np.zeros((1, 3))
    angles = np.linspace(-math.pi, math.pi, 20001)[:-1]
    step = angles[1] - angles[0]
    for d in (0.01, 0.3):
        cur = np.array([[d, 0.0, 0.0]])
        # orientation fixed at the truth: the bearing factor's integral times L_psi(0)
        eps, kappa = p.orientation_outlier_weight, p.orientation_kappa
        lp0 = (1 - eps) / (2 * math.pi * i0e(kappa)) + eps / (2 * math.pi)
        vals = [
            math.exp(pair_log_likelihoods(cur, node, RelativePose(a, 0.0), p)[0])
            for a in angles[::10]
        ]
        assert np.sum(vals) * step * 10 / lp0 == pytest.approx(1.0, rel=1e-3)


def test_likelihood_prefers_the_particle_that_agrees():
    p = LocalizationParams()
    node = np.zeros((5, 3))
    truth = Pose2D(0.3, 0.3, 0.5)
    cur = np.array([truth.as_array(), [0.3, -0.3, 0.5], [0.3, 0.3, 0.0]])
    ll = pair_log_likelihoods(cur, node, RelativePose.from_poses(Pose2D(0, 0, 0), truth), p)
    assert ll[0] > ll[1] + 5 and ll[0] > ll[2] + 5


# ---------------------------------------------------------------------- prediction
def test_prediction_moves_the_mean_by_the_odometry_and_spreads_it():
    pf = ParticleFilter(
        LocalizationParams(), Pose2D(1.0, 2.0, math.pi / 2), np.random.default_rng(0)
    )
    for _ in range(40):
        pf.predict(MotionIncrement(0.025, 0.025, TRACK))
    pose = pf.pose
    assert pose.x == pytest.approx(1.0, abs=0.02) and pose.y == pytest.approx(3.0, abs=0.02)
    assert 0.002 < pf.spread.position_m < 0.1 and pf.spread.heading_rad > 0.005
    still = ParticleFilter(LocalizationParams(), Pose2D(0, 0, 0), np.random.default_rng(0))
    still.predict(MotionIncrement(0.0, 0.0, TRACK))
    assert np.all(still.particles == 0.0)  # standing still predicts no motion


def test_pose_is_the_particle_mean_with_a_circular_heading():
    pf = ParticleFilter(
        LocalizationParams(n_particles=2), Pose2D(0, 0, 0), np.random.default_rng(0)
    )
    pf._particles = np.array([[0.0, 0.0, math.pi - 0.1], [1.0, 2.0, -math.pi + 0.1]])
    pose = pf.pose
    assert (pose.x, pose.y) == (0.5, 1.0)
    assert abs(wrap_angle(pose.theta - math.pi)) < 1e-12
    assert circular_mean([0.1, -0.1]) == pytest.approx(0.0, abs=1e-15)
    assert pf.spread.heading_rad == pytest.approx(0.1, rel=1e-2)


# ---------------------------------------------------------------------- correction
def test_tracks_a_meander_with_oracle_observations():
    """Measured (seeds 0-2, P = 100): max error 4.9-7.4 cm; odometry alone ends 29-40 cm off."""
    for seed in range(3):
        run = run_meander(seed, outlier_fraction=0.0)
        assert run.accepted == run.observations > 300
        assert run.errors_m.max() < 0.10
        assert run.errors_m[-1] < 0.4 * run.dead_reckoning_errors_m[-1]


def test_survives_twenty_percent_wild_outliers():
    """20 % of the estimates uniformly random: the gate rejects most of them, the mixture
    likelihood absorbs the rest; the error stays below 10 cm (measured 4.3-7.3 cm)."""
    for seed in range(3):
        run = run_meander(seed, outlier_fraction=0.2)
        rejected = run.observations - run.accepted
        assert 0.12 * run.observations < rejected < 0.25 * run.observations
        assert run.errors_m.max() < 0.10
        assert run.errors_m[-1] < 0.4 * run.dead_reckoning_errors_m[-1]


def test_survives_outliers_inside_the_restricted_search_window():
    """The restricted search returns estimates within ±45° of the prediction, so wild estimates
    there are harder to gate: 40 % of them uniform within ±45° of the truth in both angles.
    Measured (seeds 0-2): max error 7.0-7.6 cm (5.2-5.9 cm at 20 %), 26-31 % rejected."""
    for seed in range(3):
        run = run_meander(seed, outlier_fraction=0.4, outlier_window_rad=math.radians(45.0))
        assert run.errors_m.max() < 0.10
        assert run.errors_m[-1] < 0.4 * run.dead_reckoning_errors_m[-1]


def student_t_errors(median_deg: float, p95_deg: float) -> Callable[[np.random.Generator], float]:
    """A draw ``s · T_ν`` (radians) whose absolute value has the given median and p95."""
    ratio = p95_deg / median_deg

    def excess(nu: float) -> float:
        return float(stats.t.ppf(0.975, nu) / stats.t.ppf(0.75, nu)) - ratio

    nu = optimize.brentq(excess, 0.05, 50.0)
    scale = math.radians(median_deg) / float(stats.t.ppf(0.75, nu))
    return lambda rng: scale * float(rng.standard_t(nu))


def test_survives_the_heavy_tails_of_min_warping_in_apartments():
    """Every estimate with a heavy-tailed error: bearing median 3° and p95 60° (the issue's
    measurement between renders 25-50 cm apart in R2V apartments: median ≈ 3°, p95 19°-96°),
    orientation median 1° / p95 20° (our choice: the same tail at a third of the scale), at the
    min-warping mode's cadence (a correction every 5th cycle). Measured (seeds 0-2): max error
    9.7-17.6 cm (7.3-8.6 cm with the Gaussian errors of the other tests at this cadence),
    ending at 29-49 % of the odometry's error; the gate rejected 9-12 % of the estimates.
    Tighter gates (20°, 15°), a wider bearing core (8°) or a heavier outlier floor (ε = 0.3)
    moved the errors within the seed-to-seed spread, so the defaults stay."""
    bearing = student_t_errors(3.0, 60.0)
    orientation = student_t_errors(1.0, 20.0)
    for seed in range(3):
        run = run_meander(seed, 0.0, error_draw=lambda r: (bearing(r), orientation(r)), every=5)
        rejected = run.observations - run.accepted
        assert 0.05 * run.observations < rejected < 0.2 * run.observations
        assert run.errors_m.max() < 0.20
        assert run.errors_m[-1] < 0.6 * run.dead_reckoning_errors_m[-1]


def test_the_mixture_ignores_a_wild_bearing_that_a_pure_core_follows():
    """A broad cloud (10 cm) and one bearing 90° off the truth, gates open: with the uniform
    floor (ε = 0.1) the weights stay flat; with ε → 0 the cloud jumps towards the outlier."""
    node = np.zeros((100, 3))
    wild = NodeObservation(node, Pose2D(0, 0, 0), RelativePose(math.radians(90.0), 0.0))
    for seed in range(3):
        shifts = {}
        for eps in (0.1, 1e-6):
            p = LocalizationParams(
                initial_position_std_m=0.1,
                gate_bearing_rad=math.pi,
                gate_orientation_rad=math.pi,
                bearing_outlier_weight=eps,
                orientation_outlier_weight=eps,
            )
            pf = ParticleFilter(p, Pose2D(0.4, 0.0, 0.0), np.random.default_rng(seed))
            before = pf.pose.xy
            report = pf.correct([wild])
            shifts[eps] = (float(np.hypot(*(pf.pose.xy - before))), report.effective_sample_size)
        assert shifts[0.1][1] > 95 and shifts[1e-6][1] < 85
        assert shifts[0.1][0] < 0.02 < 0.03 < shifts[1e-6][0]


def test_gate_rejects_observations_far_from_the_prediction():
    pf = ParticleFilter(LocalizationParams(), Pose2D(0.4, 0.0, 0.0), np.random.default_rng(0))
    node = np.zeros((100, 3))
    good = NodeObservation(
        node, Pose2D(0, 0, 0), RelativePose(math.radians(5.0), math.radians(2.0))
    )
    bad_b = NodeObservation(node, Pose2D(0, 0, 0), RelativePose(math.radians(50.0), 0.0))
    bad_o = NodeObservation(node, Pose2D(0, 0, 0), RelativePose(0.0, math.radians(30.0)))
    report = pf.correct([good, bad_b, bad_o])
    assert report.accepted == (True, False, False) and report.resampled
    # close to the node the bearing is not gated (it is undefined there)
    near = ParticleFilter(LocalizationParams(), Pose2D(0.03, 0.0, 0.0), np.random.default_rng(0))
    assert near.gate(bad_b)
    # nothing accepted: the cloud is left alone
    before = pf.particles
    report = pf.correct([bad_o])
    assert report == type(report)((False,), 100.0, False)
    np.testing.assert_array_equal(pf.particles, before)


def test_same_seed_same_particles():
    a = run_meander(7, outlier_fraction=0.2).filter.particles
    b = run_meander(7, outlier_fraction=0.2).filter.particles
    np.testing.assert_array_equal(a, b)
    c = run_meander(8, outlier_fraction=0.2).filter.particles
    assert not np.array_equal(a, c)


def test_low_variance_resampling_keeps_proportions():
    pf = ParticleFilter(
        LocalizationParams(n_particles=1000, roughening_position_m=0.0, roughening_heading_rad=0.0),
        Pose2D(0, 0, 0),
        np.random.default_rng(1),
    )
    pf._particles = np.repeat(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), 500, axis=0)
    w = np.where(pf._particles[:, 0] > 0.5, 3.0, 1.0)
    pf._resample(w / w.sum())
    # low-variance resampling draws exactly round(1000 * 0.75) copies of the heavier half, +-1
    assert abs(int(np.sum(pf._particles[:, 0] > 0.5)) - 750) <= 1
