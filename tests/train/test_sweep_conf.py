"""``sweep=random64`` composes the paper's 64-trial random search, read back through Hydra and the sweeper (SPEC 5)."""

from __future__ import annotations

import dataclasses

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import ConfigCompositionException, MissingConfigException
from hydra_plugins.hydra_optuna_sweeper._impl import create_params_from_overrides
from omegaconf import OmegaConf
from omegaconf.errors import InterpolationResolutionError
from optuna.distributions import CategoricalDistribution, LogUniformDistribution

from navrl.models import AGENTS
from navrl.sweep import available_cores, register_resolvers
from navrl.train import from_conf

# Paper, appendix B: the sampled space; auxiliary weights only where the agent has the head.
SHARED = {
    "trainer.lr": LogUniformDistribution(1e-4, 5e-4),
    "loss.entropy_coeff": LogUniformDistribution(1e-4, 1e-3),
    "trainer.chunk_len": CategoricalDistribution((50, 75)),
}
AUXILIARY = {
    "depth_d1": ("loss.beta_d1", CategoricalDistribution((3.33, 10, 33))),
    "depth_d2": ("loss.beta_d2", CategoricalDistribution((1, 3.33, 10))),
    "loop_closure": ("loss.beta_l", CategoricalDistribution((1, 3.33, 10))),
}


@pytest.fixture(scope="module")
def hydra_conf():
    register_resolvers()
    GlobalHydra.instance().clear()
    with initialize_config_module(config_module="navrl.conf", version_base="1.3"):
        yield
    GlobalHydra.instance().clear()


def _compose(overrides: list[str]):
    return compose(config_name="config", overrides=overrides, return_hydra_config=True)


def _search_space(conf) -> tuple[dict, dict]:
    """The sweeper's own reading of ``hydra.sweeper.params``: (distributions, fixed values)."""
    return create_params_from_overrides([f"{k}={v}" for k, v in conf.hydra.sweeper.params.items()])


@pytest.mark.parametrize("agent", sorted(AGENTS))
def test_random64_is_the_papers_space_for_each_agent(hydra_conf, agent: str) -> None:
    conf = _compose(["sweep=random64", f"agent={agent}"])
    sweeper = conf.hydra.sweeper
    assert sweeper._target_.endswith("OptunaSweeper") and sweeper.n_trials == 64
    assert sweeper.direction == "maximize" and sweeper.max_failure_rate == 1.0
    assert sweeper.sampler._target_ == "optuna.samplers.RandomSampler" and isinstance(sweeper.sampler.seed, int)
    distributions, fixed = _search_space(conf)
    config = AGENTS[agent]
    expected = dict(SHARED)
    expected.update({key: dist for head, (key, dist) in AUXILIARY.items() if getattr(config, head)})
    assert distributions == expected and fixed == {}
    assert conf.trainer.name == "a3c" and conf.hydra.launcher._target_.endswith("BasicLauncher")


def test_every_sampled_value_is_a_valid_training_config(hydra_conf) -> None:
    distributions, _ = _search_space(_compose(["sweep=random64", "agent=nav_a3c_d1d2l"]))
    for pick in (0, -1):  # the ends of every range
        overrides = []
        for key, dist in distributions.items():
            value = dist.choices[pick] if isinstance(dist, CategoricalDistribution) else \
                (dist.low, dist.high)[pick]
            overrides.append(f"{key}={value}")
        cfg = from_conf(OmegaConf.to_container(compose(config_name="config", overrides=[
            "sweep=random64", "agent=nav_a3c_d1d2l", *overrides]), resolve=True))
        assert cfg.trainer == "a3c" and cfg.chunk_len in (50, 75) and 1e-4 <= cfg.lr <= 5e-4
        assert cfg.loss["beta_d1"] in (3.33, 33) and cfg.loss["beta_l"] in (1, 10)


def test_every_knob_stays_overridable(hydra_conf) -> None:
    conf = _compose(["sweep=random64", "agent=nav_a3c", "agent.options.reward_clip=true", "trainer=batched",
                     "hydra.sweeper.n_trials=3", "hydra.sweeper.sampler.seed=7", "trainer.total_steps=500"])
    cfg = from_conf(OmegaConf.to_container(compose(config_name="config", overrides=[
        "sweep=random64", "agent=nav_a3c", "agent.options.reward_clip=true", "trainer=batched"]), resolve=True))
    assert cfg.agent.options["reward_clip"] is True and cfg.trainer == "batched"
    assert conf.hydra.sweeper.n_trials == 3 and conf.hydra.sweeper.sampler.seed == 7
    assert conf.trainer.total_steps == 500


@pytest.mark.parametrize(("launcher", "target"), [
    ("basic", "BasicLauncher"), ("joblib", "JoblibLauncher"), ("submitit_local", "LocalLauncher"),
    ("submitit_slurm", "SlurmLauncher"),
])
def test_launchers_are_config_choices(hydra_conf, launcher: str, target: str) -> None:
    conf = _compose(["sweep=random64", f"launcher={launcher}", "trainer.num_workers=1"])
    launched = OmegaConf.to_container(conf.hydra.launcher, resolve=True)
    assert launched["_target_"].endswith(target)
    batch = OmegaConf.to_container(conf.hydra.sweeper, resolve=True)["n_jobs"]
    expected = {"basic": 1, "joblib": available_cores(), "submitit_local": available_cores(),
                "submitit_slurm": 64}[launcher]
    assert batch == expected
    if launcher == "joblib":
        assert launched["n_jobs"] == available_cores()
    if launcher == "submitit_slurm":
        assert launched["cpus_per_task"] == 1


def test_parallel_trials_do_not_oversubscribe_the_cores(hydra_conf) -> None:
    conf = _compose(["sweep=random64", "launcher=joblib", f"trainer.num_workers={available_cores() + 1}"])
    assert OmegaConf.to_container(conf.hydra.launcher, resolve=True)["n_jobs"] == 1
    conf = _compose(["sweep=random64", "launcher=joblib"])  # a3c default: one worker per core
    assert OmegaConf.to_container(conf.hydra.launcher, resolve=True)["n_jobs"] == 1


def test_slurm_needs_the_worker_count(hydra_conf) -> None:
    conf = _compose(["sweep=random64", "launcher=submitit_slurm"])
    with pytest.raises(InterpolationResolutionError, match="trainer.num_workers"):
        OmegaConf.to_container(conf.hydra.launcher, resolve=True)


def test_unknown_launcher_lists_the_choices(hydra_conf) -> None:
    with pytest.raises(MissingConfigException) as err:
        _compose(["sweep=random64", "launcher=ray"])
    assert all(name in str(err.value) for name in ("basic", "joblib", "submitit_local", "submitit_slurm"))


def test_launcher_without_the_sweep_is_refused(hydra_conf) -> None:
    with pytest.raises(ConfigCompositionException, match="launcher"):
        _compose(["launcher=joblib"])


def test_search_space_files_cover_every_agent() -> None:
    from importlib import resources
    from pathlib import Path

    conf = Path(str(resources.files("navrl.conf")))
    assert sorted(p.stem for p in (conf / "search_space").glob("*.yaml")) == sorted(AGENTS)
    assert {f.name for f in dataclasses.fields(AGENTS["nav_a3c"])} >= set(AUXILIARY)
