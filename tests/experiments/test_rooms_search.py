"""Leave-one-environment-out search (Sections 5.2.3.3, 5.3.3) on synthetic maps."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import (
    LabelledMap,
    border_labels,
    dataset_from_maps,
    load_dataset,
    node_rooms,
)
from floorbot.experiments.rooms_search import (
    GRIDS,
    SearchResult,
    SearchRun,
    evaluate,
    evaluate_borders,
    evaluate_factors,
    evaluate_true_borders,
    evaluate_with_predictions,
    grid_subset,
    hard_edge_training,
    held_out_classification,
    held_out_hard_predictions,
    held_out_predictions,
    noisy_borders,
    plot_search,
    search,
    search_report_markdown,
)
from floorbot.experiments.rooms_synthetic import rooms_in_a_row, synthetic_map
from floorbot.rooms import FEATURE_SETS, compute_edge_features

NO_CAMERA = FEATURE_SETS["no-camera"]

LAYOUTS = [
    dict(widths_m=(2.2, 2.0), door_y_m=[0.6]),
    dict(widths_m=(1.8, 2.2, 1.8)),
    dict(widths_m=(2.4, 1.8), door_y_m=[1.2]),
]


@pytest.fixture(scope="module")
def dataset():
    maps = []
    for k, kw in enumerate(LAYOUTS):
        world = rooms_in_a_row(depth_m=1.8, name=f"env{k}", **kw)
        for seed in range(2):
            syn = synthetic_map(world, np.random.default_rng([k, seed]))
            f = compute_edge_features(syn.topo, syn.obstacles)
            rooms = node_rooms(world, syn.true_poses[:, :2])
            maps.append(
                LabelledMap(
                    f"m{k}{seed}", world.name, f, rooms, border_labels(f.graph, rooms), rooms
                )
            )
    return dataset_from_maps(maps)


def test_grid_sizes_match_tables_5_4_and_5_9() -> None:
    assert (len(GRIDS["full"]), len(GRIDS["fine"]), len(GRIDS["extrafine"])) == (1440, 600, 495)
    basic = set(GRIDS["basic"])
    assert len(basic) == 480
    assert len(set(GRIDS["no-camera"]) - basic) == 316
    assert len(set(GRIDS["no-ceiling"]) - basic) == 300


def test_dataset_round_trip(dataset, tmp_path) -> None:
    dataset.save(tmp_path / "d.npz", "k")
    back, key = load_dataset(tmp_path / "d.npz")
    assert key == "k" and back.n_maps == 6
    np.testing.assert_array_equal(back.edges, dataset.edges)
    assert len(back.map_rooms(5)) == back.n_nodes[5]


def test_evaluate_and_search(dataset) -> None:
    res = evaluate(dataset, (2.0**-3, 2.0**-3, 40.0, 60.0), ("length", "passage_width"))
    assert len(res.impurities) == 6 and res.mean < 0.02
    uniform = evaluate(dataset, None)
    assert len(uniform.impurities) == 6 and np.isnan(uniform.C)
    results = search(dataset, "default", "no-camera", n_jobs=2)
    assert len(results) == 1
    assert results[0].impurities == res.impurities  # same seed, same splits, same result


def test_evaluate_segments_with_the_held_out_predictions(dataset) -> None:
    params = (2.0**-3, 2.0**-3, 40.0, 60.0)
    features = ("length", "passage_width")
    res, border = evaluate_with_predictions(dataset, params, features)
    np.testing.assert_array_equal(border, held_out_predictions(dataset, params, features))
    assert res.impurities == evaluate(dataset, params, features).impurities
    assert res.impurities == evaluate_borders(dataset, border, 60.0)
    y = dataset.y == 1
    assert (border & y).sum() > 0.5 * y.sum()  # the doors of these rooms are easy
    _, none = evaluate_with_predictions(dataset, None)
    assert not none.any()


def test_held_out_weight_factors(dataset) -> None:
    """Binary factors are 1 / rho on the predicted borders; the Outlook's Platt factors
    (Section 5.6) lie in [1 / rho, 1], lower on border edges, and segment these rooms too."""
    params = (2.0**-3, 2.0**-3, 40.0, 60.0)
    features = ("length", "passage_width")
    border, factors = held_out_classification(dataset, params, features)
    np.testing.assert_array_equal(border, held_out_predictions(dataset, params, features))
    np.testing.assert_array_equal(factors, np.where(border, 1 / 60.0, 1.0))
    assert np.allclose(evaluate_factors(dataset, factors), evaluate_borders(dataset, border, 60.0))
    border_p, platt = held_out_classification(dataset, params, features, "platt", 4)
    np.testing.assert_array_equal(border_p, border)  # the same SVCs decide the classes
    assert platt.min() >= 1 / 60.0 and platt.max() <= 1.0
    y = dataset.y == 1
    assert np.median(platt[y]) < np.median(platt[~y])
    assert np.mean(evaluate_factors(dataset, platt)) < np.mean(evaluate(dataset, None).impurities)


def test_hard_edge_training(dataset) -> None:
    """The Outlook's scheme (Section 5.6): every border edge, a sample of the interior ones,
    then the interior edges the cut ran through."""
    params = (2.0**-3, 2.0**-3, 40.0, 60.0)
    features = ("length", "passage_width")
    maps = np.arange(4)
    clf, chosen = hard_edge_training(dataset, maps, params, features, 0.2, rounds=0)
    on_maps = np.isin(dataset.edge_map, maps)
    y = dataset.y == 1
    assert chosen[on_maps & y].all() and not chosen[~on_maps].any()
    share = chosen[on_maps & ~y].mean()
    n = (on_maps & ~y).sum()
    assert abs(share - 0.2) < 5 * np.sqrt(0.16 / n)  # seeded draw, ~5 standard deviations
    assert clf.border_weight == pytest.approx(40.0 * share)
    _, grown = hard_edge_training(dataset, maps, params, features, 0.2, rounds=2)
    assert (grown >= chosen).all()  # rounds only add edges
    predicted = held_out_hard_predictions(dataset, params, features, 0.2, rounds=1)
    impurities = evaluate_borders(dataset, predicted, 60.0)
    assert np.mean(impurities) < np.mean(evaluate(dataset, None).impurities)
    with pytest.raises(InputError, match="interior_fraction"):
        hard_edge_training(dataset, maps, params, features, 0.0)
    with pytest.raises(InputError, match="rounds"):
        hard_edge_training(dataset, maps, params, features, 0.2, rounds=-1)


def test_noisy_borders(dataset) -> None:
    y = dataset.y == 1
    np.testing.assert_array_equal(noisy_borders(dataset, 1.0, 0.0), y)
    assert evaluate_borders(dataset, y, 60.0) == evaluate_true_borders(dataset, 60.0).impurities
    noisy = noisy_borders(dataset, 0.5, 0.3, seed=1)
    # seeded binomial draws; tolerance ~5 standard deviations of each rate
    n_pos, n_neg = y.sum(), (~y).sum()
    assert abs((noisy & y).sum() / n_pos - 0.5) < 5 * np.sqrt(0.25 / n_pos)
    assert abs((noisy & ~y).sum() / n_neg - 0.3) < 5 * np.sqrt(0.21 / n_neg)
    np.testing.assert_array_equal(noisy, noisy_borders(dataset, 0.5, 0.3, seed=1))
    assert not np.array_equal(noisy, noisy_borders(dataset, 0.5, 0.3, seed=2))
    for recall, fpr in ((1.5, 0.0), (1.0, -0.1)):
        with pytest.raises(InputError, match="within"):
            noisy_borders(dataset, recall, fpr)


def test_search_with_an_interior_sample(dataset) -> None:
    """Every held-out classifier trained on all border edges and a sample of the interior ones:
    a different training from the full one, still separating these rooms."""
    params = (2.0**-3, 2.0**-3, 40.0, 60.0)
    features = ("length", "passage_width")
    full = held_out_predictions(dataset, params, features)
    sampled = held_out_predictions(dataset, params, features, interior_fraction=0.3)
    assert not np.array_equal(full, sampled)
    res = evaluate(dataset, params, features, interior_fraction=0.3)
    assert res.impurities == evaluate_borders(dataset, sampled, 60.0)
    assert res.mean < np.mean(evaluate(dataset, None).impurities)
    (found,) = search(dataset, "default", "no-camera", interior_fraction=0.3)
    assert (
        found.impurities == evaluate(dataset, params, NO_CAMERA, interior_fraction=0.3).impurities
    )
    with pytest.raises(InputError, match="interior-sample"):
        search(dataset, "default", interior_fraction=0.0)


def test_bad_search_input(dataset) -> None:
    with pytest.raises(InputError, match="grid"):
        search(dataset, "huge")
    single = type(dataset)(**{**dataset.__dict__, "environments": ["same"] * dataset.n_maps})
    with pytest.raises(InputError, match="two environments"):
        search(single, "default")


def test_grid_subsets() -> None:
    assert grid_subset("fine", limit=5) == GRIDS["fine"][:5]
    picked = grid_subset("fine", sample=7, sample_seed=3)
    assert len(set(picked)) == 7 and set(picked) <= set(GRIDS["fine"])
    order = [GRIDS["fine"].index(c) for c in picked]
    assert order == sorted(order)  # kept in grid order
    assert picked == grid_subset("fine", sample=7, sample_seed=3)
    assert picked != grid_subset("fine", sample=7, sample_seed=4)
    assert grid_subset("default", sample=5) == GRIDS["default"]
    with pytest.raises(InputError, match="not both"):
        grid_subset("fine", limit=2, sample=2)
    with pytest.raises(InputError, match="at least 1"):
        grid_subset("fine", sample=0)


def test_search_runs_only_the_subset(dataset) -> None:
    results = search(dataset, "fine", "no-camera", limit=2)
    assert {(r.C, r.gamma, r.border_weight, r.rho) for r in results} == set(GRIDS["fine"][:2])


def _result(log2_c: float, log2_g: float, w: float, rho: float, mean: float) -> SearchResult:
    return SearchResult(2.0**log2_c, 2.0**log2_g, w, rho, ("length",), (mean - 0.01, mean + 0.01))


def test_search_report_sets_the_best_rows_beside_table_5_5() -> None:
    results = [_result(-3, -3, 40, 60, 0.08), _result(1, -5, 20, 40, 0.09)]
    uniform = _result(0, 0, 0, 1, 0.15)
    run = SearchRun("full", "sample of seed 0", "default", 0.05, 31, 8, 100.0, 2)
    text = search_report_markdown(run, results, uniform, top=2)
    assert "2 combinations of 1440 (sample of seed 0)" in text
    assert "0.05 of the interior edges" in text and "projected to 40 workers" in text
    assert "| 1 | -3 | -3 | 40 | 60 | 8.00 | 8.00 | -3, -3, 40, 60 | 3.13 | 1.04 |" in text
    assert "| 8 | | | | | | | 5, -11, 60, 60 | 3.74 | 1.37 |" not in text  # ours end at rank 2
    assert text.count("\n| ") >= 4 and "uniform | | | | 15.00 | 15.00 |" in text
    whole = SearchRun("fine", "", "default", 1.0, 31, 8, 100.0, 1)
    fine = search_report_markdown(whole, results, uniform)
    assert "Table 5.5" not in fine and "all edges (the dissertation's training)" in fine


def test_plot_search_draws_a_panel_per_weight_and_rho(tmp_path) -> None:
    results = [_result(c, g, w, r, 0.1 + 0.01 * c) for c in (-1, 1) for g in (-3, -1)
               for w, r in ((40, 60), (40, 80))]  # fmt: skip
    plot_search(results, tmp_path / "s.png")
    assert (tmp_path / "s.png").stat().st_size > 10_000
    with pytest.raises(InputError, match="no results"):
        plot_search([], tmp_path / "t.png")
