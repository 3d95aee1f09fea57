from floorbot.experiments.report import side_by_side
from floorbot.experiments.thesis import ThesisTable


def test_side_by_side_places_values():
    thesis = ThesisTable("t", ("a", "b"), {"M": (1.0, 2.0)})
    text = side_by_side(
        "T", {"M": {"a": 0.5, "b": float("nan")}, "N": {"a": 3.0}}, thesis, ["a", "b"]
    )
    lines = text.strip().splitlines()
    assert lines[2] == "| method | a (ours) | a (thesis) | b (ours) | b (thesis) |"
    assert lines[4] == "| M | 0.50 | 1.00 | - | 2.00 |"
    assert lines[5] == "| N | 3.00 | - | - | - |"
