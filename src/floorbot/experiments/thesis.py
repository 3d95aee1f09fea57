"""The dissertation's headline tables (``../shared/reference/thesis-tables.yaml``).

Reports print our figures beside these. The file lives outside the package (it is shared
reference material); :func:`thesis_tables_path` finds it next to the repository.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from floorbot.errors import InputError

ENV_VAR = "FLOORBOT_THESIS_TABLES"


def thesis_tables_path() -> Path:
    """Location of ``thesis-tables.yaml``: ``$FLOORBOT_THESIS_TABLES`` or ``../shared/reference``.

    Raises
    ------
    InputError
        If the file cannot be found.
    """
    env = os.environ.get(ENV_VAR)
    candidates = [Path(env)] if env else []
    repo = Path(__file__).resolve().parents[3]
    candidates += [
        repo.parent / "shared" / "reference" / "thesis-tables.yaml",
        Path.cwd().parent / "shared" / "reference" / "thesis-tables.yaml",
    ]
    for c in candidates:
        if c.is_file():
            return c
    raise InputError(
        "thesis-tables.yaml",
        f"not found (looked in {', '.join(str(c) for c in candidates)}; set {ENV_VAR})",
    )


@dataclass(frozen=True)
class ThesisTable:
    """One table: column names and rows keyed by method/condition name."""

    name: str
    columns: tuple[str, ...]
    rows: dict[str, tuple[Any, ...]]

    def value(self, row: str, column: str) -> Any:
        """One cell; raises KeyError naming the table if absent."""
        if row not in self.rows:
            raise KeyError(f"{self.name}: no row {row!r}")
        return self.rows[row][self.columns.index(column)]


@lru_cache(maxsize=1)
def _load(path: str) -> dict[str, Any]:
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict):
        raise InputError(path, "expected a mapping of tables")
    return data


def thesis_table(name: str) -> ThesisTable:
    """Load table ``name`` (e.g. ``"table_3_1_same_db_full_res"``)."""
    path = thesis_tables_path()
    data = _load(str(path))
    if name not in data:
        raise InputError(str(path), f"no table {name!r}; have {', '.join(sorted(data))}")
    raw = dict(data[name])
    columns = tuple(raw.pop("columns"))
    rows = {str(k): tuple(v) for k, v in raw.items()}
    for k, v in rows.items():
        if len(v) != len(columns):
            raise InputError(
                str(path), f"row has {len(v)} values for {len(columns)} columns", f"{name}.{k}"
            )
    return ThesisTable(name, columns, rows)
