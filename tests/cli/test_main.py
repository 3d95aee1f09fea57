import pytest

from floorbot.cli.main import main


def test_no_command_prints_help(capsys):
    assert main([]) == 1
    assert "usage: floorbot" in capsys.readouterr().out


def test_unknown_benchmark_is_one_line_error(capsys):
    assert main(["bench", "no-such-benchmark"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("floorbot: error: no-such-benchmark")


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert "floorbot" in capsys.readouterr().out
