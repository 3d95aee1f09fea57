import pytest

from floorbot.errors import InputError
from floorbot.experiments.thesis import thesis_table


def test_table_3_1_values():
    t = thesis_table("table_3_1_same_db_full_res")
    assert t.value("Min-warping", "orient_median") == pytest.approx(0.54)
    assert t.value("SIFT two-point", "bearing_median") == pytest.approx(0.64)


def test_unknown_table_names_file():
    with pytest.raises(InputError, match="no table"):
        thesis_table("table_9_9")
