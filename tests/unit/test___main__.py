"""The command line, python -m dualarm: its table of commands, the precompile step with its
progress bar, and the montecarlo report, with every setting an option (nothing read from the
environment)."""

from __future__ import annotations

import io
import os
import subprocess
import sys

import pytest

import dualarm.__main__ as cli
from dualarm.__main__ import COMMANDS, main, progress_line
from dualarm.base import jit


def test_usage_lists_every_command(capsys):
    assert main([]) == 2
    out = capsys.readouterr().out
    assert out.startswith("usage: python -m dualarm COMMAND")
    for name in COMMANDS:
        assert name in out
    assert main(["--help"]) == 0
    assert main(["no-such-command"]) == 2
    assert "unknown command 'no-such-command'" in capsys.readouterr().err


def test_montecarlo_quick_report(capsys, monkeypatch):
    """The short variant with two runs: the grid of QUICK_STUDIES, then the Monte Carlo line;
    the environment's quick switch is not what makes it short (the option is)."""
    monkeypatch.delenv("DUALARM_MC_QUICK", raising=False)
    assert main(["montecarlo", "--quick", "--runs", "2", "--quiet"]) == 0
    captured = capsys.readouterr()
    out = captured.out
    assert "reaching time over lambda_min(R) x eps" in out and "all below t_max: True" in out
    assert out.count("\n  ") >= 5  # header and the four points of the 2 x 2 grid
    assert "Monte Carlo, 2 runs of 1.5 s" in out and "keep |e_x| <= 3.33 mm" in out
    # --quiet: no progress line (a first compile on a cold cache still says so, on its own line)
    err = [ln for ln in captured.err.splitlines() if not ln.startswith("dualarm: compiling ")]
    assert err == []


def test_progress_line_rewrites_one_line():
    stream = io.StringIO()
    progress, close = progress_line("Monte Carlo", stream)
    progress(1, 2)
    progress(2, 2)
    close()
    text = stream.getvalue()
    assert text.count("\r") == 2 and "2/2 runs" in text and text.endswith("\n")
    quiet = io.StringIO()
    progress, close = progress_line("x", quiet, enabled=False)
    progress(1, 1)
    close()
    assert quiet.getvalue() == ""


def test_python_dash_m_runs_the_table():
    proc = subprocess.run(
        [sys.executable, "-m", "dualarm", "--help"], capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0 and "montecarlo" in proc.stdout


def _fake_steps(calls, groups=("a", "a", "b")):
    return [
        cli.Step(f"step {i}", lambda i=i: calls.append(i), group, float(i + 1))
        for i, group in enumerate(groups)
    ]


def test_precompile_shows_a_progress_bar(monkeypatch, tmp_path):
    calls = []
    monkeypatch.setattr(cli, "precompile_steps", lambda: _fake_steps(calls, ("a", "b")))
    monkeypatch.setattr(jit, "JIT_ENABLED", True)
    monkeypatch.setattr(jit, "CACHE_DIR", tmp_path / "numba-x")
    out = io.StringIO()
    cli.precompile(stream=out)
    text = out.getvalue()
    assert calls == [0, 1]
    assert "[" + "#" * 12 + "-" * 12 + "] 1/2 step 0:" in text
    assert "[" + "#" * 24 + "] 2/2 step 1:" in text
    assert "every entry point compiled" in text


def test_precompile_marks_each_group_done_and_skips_it(monkeypatch, tmp_path):
    """A group is marked done once all its steps ran; a second call runs only what a failed
    call left, and none once every group is done."""
    calls = []
    steps = _fake_steps(calls)

    def boom():
        raise RuntimeError("compile failed")

    monkeypatch.setattr(jit, "JIT_ENABLED", True)
    monkeypatch.setattr(jit, "CACHE_DIR", tmp_path / "numba-x")
    monkeypatch.setattr(cli, "precompile_steps", lambda: steps[:2] + [steps[2]._replace(call=boom)])
    with pytest.raises(RuntimeError, match="compile failed"):
        cli.precompile(stream=io.StringIO())
    assert calls == [0, 1]
    assert [s.what for s in cli.missing_steps(steps)] == ["step 2"]
    monkeypatch.setattr(cli, "precompile_steps", lambda: steps)
    cli.precompile(stream=io.StringIO())
    assert calls == [0, 1, 2] and cli.missing_steps(steps) == []
    out = io.StringIO()
    cli.precompile(stream=out)
    assert calls == [0, 1, 2] and "compiled already" in out.getvalue()
    assert cli.precompile_jobs(2, stream=out) < 60  # nothing missing: no process started
    assert out.getvalue().count("compiled already") == 2


@pytest.mark.skipif(not jit.JIT_ENABLED, reason="nothing is compiled without the JIT")
def test_listing_what_is_missing_compiles_nothing(tmp_path):
    """The book build asks for the missing steps before it starts the compiling processes:
    with an empty compile cache, that question compiles no kernel (a compile would say so on
    stderr, dualarm.base.cold_start) and finds every group missing."""
    code = (
        "from dualarm.__main__ import missing_steps, precompile_steps\n"
        "print(len(missing_steps()), len(precompile_steps()))"
    )
    env = dict(os.environ, DUALARM_CACHE_DIR=str(tmp_path))
    proc = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "compiling" not in proc.stderr, proc.stderr[-2000:]
    missing, steps = (int(n) for n in proc.stdout.split())
    assert missing == steps > 0
    assert not any(tmp_path.rglob("*.nbi"))  # nothing cached: nothing was compiled


def test_precompile_parts_keep_groups_whole_and_balance_them():
    steps = _fake_steps([], ("loop", "loop", "model", "model", "wall", "small"))
    weights = {}
    for s in steps:
        weights[s.group] = weights.get(s.group, 0.0) + s.weight
    for n in (1, 2, 3, 5):
        parts = cli.precompile_parts(steps, n)
        assert len(parts) == n
        flat = [s for part in parts for s in part]
        assert sorted(s.what for s in flat) == sorted(s.what for s in steps)  # each once
        for part in parts:
            assert part == [s for s in steps if s in part]  # the steps' order
            for group in {s.group for s in part}:  # whole groups
                assert [s for s in part if s.group == group] == [
                    s for s in steps if s.group == group
                ]
    two = [sum(s.weight for s in part) for part in cli.precompile_parts(steps, 2)]
    assert sorted(two) == [10.0, 11.0]  # model 7 + loop 3 against small 6 + wall 5
    with pytest.raises(ValueError, match="n"):
        cli.precompile_parts(steps, 0)


def test_every_step_names_what_it_compiles():
    steps = cli.precompile_steps()
    names = [step.what for step in steps]
    assert any("simulate)" in n for n in names) and any("simulate_batch" in n for n in names)
    assert len(set(names)) == len(names)
    groups = [step.group for step in steps]
    # a group's steps are adjacent (one process runs them in order), the loop's batch with it
    assert [g for i, g in enumerate(groups) if i == 0 or groups[i - 1] != g] == list(
        dict.fromkeys(groups)
    )
    batch = next(s for s in steps if "simulate_batch" in s.what)
    assert batch.group == next(s for s in steps if "simulate)" in s.what).group
    assert all(step.weight > 0 for step in steps)


def test_the_part_option_is_checked(capsys):
    for bad in ("2/2", "x", "1/0", "-1/2"):
        with pytest.raises(SystemExit):
            main(["precompile", "--part", bad])
        assert "--part" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["precompile", "--jobs", "0"])
    assert "--jobs" in capsys.readouterr().err


def test_the_command_line_without_the_jit():
    env = dict(os.environ, DUALARM_NO_JIT="1")
    out = subprocess.run([sys.executable, "-m", "dualarm", "precompile"], env=env,
                         capture_output=True, text=True, timeout=300, check=True)  # fmt: skip
    assert "nothing to compile" in out.stdout
