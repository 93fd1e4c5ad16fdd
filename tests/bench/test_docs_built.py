"""The docs that commands build: the lab record's index and the paper's tables are what the commands make."""

from __future__ import annotations

from pathlib import Path
from types import ModuleType, SimpleNamespace

import pytest

from navrl.report.beside import cell, table2_beside_markdown
from navrl.report.paper import TABLE1, TABLE2, paper_auc


def test_every_results_directory_has_an_experiment_yaml_with_every_key(experiments_script: ModuleType) -> None:
    errors = []
    for directory in experiments_script.directories():
        try:
            experiments_script.load(directory)
        except ValueError as error:
            errors.append(str(error))
    assert not errors, "\n".join(errors)


def test_the_experiments_index_is_what_its_command_builds(experiments_script: ModuleType) -> None:
    text = experiments_script.DOC.read_text()
    assert experiments_script.splice(text, experiments_script.index()) == text, (
        "docs/experiments.md is stale: run `python benchmarks/experiments.py`")


def test_docs_results_and_the_readme_table_are_what_their_command_builds(results_doc_script: ModuleType) -> None:
    doc, table = results_doc_script.build(results_doc_script.manifest())
    assert results_doc_script.DOC.read_text() == doc, "docs/results.md is stale: run python benchmarks/results_doc.py"
    readme = results_doc_script.README.read_text()
    assert results_doc_script.splice_readme(readme, table) == readme, "the README's results table is stale"


def _write(directory: Path, text: str) -> Path:
    directory.mkdir(parents=True)
    (directory / "experiment.yaml").write_text(text)
    return directory


GOOD = ("date: 2026-12-21\nworld: dmlab\nquestion: q?\nchanges: none\ncommand: python x.py\n"
        "seeds: [0, 1]\nbudget: 150000 agent steps\nverdict: it learns\n")


def test_a_good_experiment_yaml_loads_with_its_values(experiments_script: ModuleType, tmp_path: Path) -> None:
    meta = experiments_script.load(_write(tmp_path / "a", GOOD))
    assert (meta["date"], meta["world"], meta["seeds"]) == ("2026-12-21", "dmlab", [0, 1])
    built = experiments_script.index(tmp_path)
    assert "| [`a`](#a) | 2026-12-21 | DeepMind Lab's scale | q? | it learns |" in built  # the index row
    assert "### `a`" in built and "- **Command.** `python x.py`" in built and "seeds 0, 1" in built  # its record


def test_the_index_links_each_record_by_githubs_anchor_and_answers_with_the_verdicts_first_sentence(
        experiments_script: ModuleType) -> None:
    assert experiments_script.anchor("i_maze-s-lr2.4e-4-ent2.7e-3-c50") == "i_maze-s-lr24e-4-ent27e-3-c50"
    verdict = "No: AUC 3.07 against 6.60 (random 2.87). The policy stayed near uniform."
    assert experiments_script.answer(verdict) == "No: AUC 3.07 against 6.60 (random 2.87)."


@pytest.mark.parametrize("text, names", [
    (GOOD.replace("verdict: it learns\n", ""), "missing ['verdict']"),
    (GOOD + "colour: red\n", "unknown ['colour']"),
    (GOOD.replace("world: dmlab", "world: mars"), "world is 'mars'"),
    (GOOD.replace("seeds: [0, 1]", "seeds: 0-1"), "seeds is '0-1'"),
    (GOOD.replace("question: q?", "question: why: this"), "not valid YAML"),
    ("- a\n- b\n", "expected a mapping"),
])
def test_a_bad_experiment_yaml_is_rejected_naming_the_problem(experiments_script: ModuleType, tmp_path: Path,
                                                             text: str, names: str) -> None:
    with pytest.raises(ValueError, match=names.replace("[", r"\[").replace("]", r"\]").replace("?", r"\?")):
        experiments_script.load(_write(tmp_path / "a", text))


def test_a_directory_without_experiment_yaml_is_named(experiments_script: ModuleType, tmp_path: Path) -> None:
    (tmp_path / "bare").mkdir()
    with pytest.raises(ValueError, match="bare: no experiment.yaml"):
        experiments_script.index(tmp_path)


def test_the_papers_two_tables_agree_where_they_overlap() -> None:
    # Nav A3C+D2 is in both tables: the same AUC for each of the five mazes.
    for maze, row in TABLE2.items():
        assert TABLE1[(maze, "nav_a3c_d2")].auc == row["nav_a3c_d2"]
    assert paper_auc("static_small", "nav_a3c*") == 60.1  # Table 2 only
    assert paper_auc("static_small", "ff_a3c*") == 41.3  # Table 1
    assert paper_auc("tiny", "nav_a3c_d2") is None


def test_table2_puts_the_papers_value_beside_ours_and_bolds_our_best() -> None:
    rows = [{"maze": "static_small", "nav_a3c*": 20.0, "nav_a3c_d2": 50.0, "ff_a3c": None}]
    text = table2_beside_markdown(["ff_a3c", "nav_a3c*", "nav_a3c_d2"], rows)
    assert text.splitlines()[2] == "| **Static 1** | — | 20.0 (60.1) | **50.0** (104.3) |"
    assert cell("1.0", None) == "1.0"


def test_the_configuration_column_names_each_agents_own_overrides(results_doc_script: ModuleType) -> None:
    same = [{"agent": a, "overrides": ["maze=i_maze", "trainer=batched", "trainer.lr=2e-4", *clip]}
            for a, clip in (("nav_a3c_d2", []), ("ff_a3c*", ["agent.options.reward_clip=true"]))]
    assert results_doc_script._configuration(same) == (
        "`trainer=batched` `trainer.lr=2e-4` (the * agents: `agent.options.reward_clip=true`)")
    own = [{"agent": "nav_a3c_d2", "overrides": ["trainer=batched", "trainer.lr=1e-4", "seed=1"]},
           {"agent": "ff_a3c*", "overrides": ["trainer=batched", "agent.options.reward_clip=true"]}]
    assert results_doc_script._configuration(own) == (
        "`trainer=batched`; FF A3C*: nothing more; Nav A3C+D2: `trainer.lr=1e-4` "
        "(the * agents: `agent.options.reward_clip=true`)")
    shared = [{"agent": a, "overrides": ["trainer=batched", lr]}
              for a, lr in (("nav_a3c_d2", "trainer.lr=2.4e-4"), ("nav_a3c*", "trainer.lr=2.4e-4"),
                            ("ff_a3c*", "trainer.lr=2e-4"))]
    assert results_doc_script._configuration(shared) == (
        "`trainer=batched`; FF A3C*: `trainer.lr=2e-4`; Nav A3C* and Nav A3C+D2: `trainer.lr=2.4e-4`")


def test_the_budget_counts_seeds_per_agent_and_names_a_range_where_they_differ(
        results_doc_script: ModuleType) -> None:
    def groups(*runs: int) -> list[SimpleNamespace]:  # the one field _seeds reads: a group's runs, best first
        return [SimpleNamespace(ranked=[None] * n) for n in runs]

    assert results_doc_script._seeds(groups(1)) == "1 seed"
    assert results_doc_script._seeds(groups(2, 2)) == "2 seeds"
    assert results_doc_script._seeds(groups(3, 2, 3)) == "2-3 seeds"
