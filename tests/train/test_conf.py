"""The Hydra config tree composes for every maze x agent pair and maps onto TrainConfig (SPEC section 5)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import pytest
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import ConfigCompositionException
from omegaconf import OmegaConf

from navrl.envs.registry import maze_names
from navrl.models import AGENTS
from navrl.train import TrainConfig, from_conf

CONF = Path(str(resources.files("navrl.conf")))


@pytest.fixture(scope="module")
def hydra_conf():
    GlobalHydra.instance().clear()
    with initialize_config_module(config_module="navrl.conf", version_base="1.3"):
        yield
    GlobalHydra.instance().clear()


def _train_config(overrides: list[str]) -> TrainConfig:
    conf = compose(config_name="config", overrides=overrides)
    return from_conf(OmegaConf.to_container(conf, resolve=True))


def test_groups_cover_every_maze_and_agent() -> None:
    assert sorted(p.stem for p in (CONF / "maze").glob("*.yaml")) == sorted(maze_names())
    assert sorted(p.stem for p in (CONF / "agent").glob("*.yaml")) == sorted(AGENTS)
    assert {p.stem for p in (CONF / "trainer").glob("*.yaml")} == {"a3c", "batched"}
    assert {"csv", "tensorboard", "wandb", "mlflow"} <= {p.stem for p in (CONF / "logger").glob("*.yaml")}


def _check_pair(maze: str, agent: str) -> None:
    cfg = _train_config([f"maze={maze}", f"agent={agent}", "trainer=a3c"])
    assert (cfg.maze.name, cfg.agent.name, cfg.trainer) == (maze, agent, "a3c")
    assert cfg.maze.kwargs()["width"] == 84 and "episode_steps" not in cfg.maze.kwargs()
    assert cfg.agent.options == {"lstm1_size": 64, "reward_clip": False, "reward_scale": None, "init": "orthogonal"}


@pytest.mark.parametrize("maze", maze_names())
def test_every_maze_and_every_agent_compose(hydra_conf, maze: str) -> None:
    # The maze and agent groups do not interpolate each other's values: each maze with one agent,
    # and (once) each agent with one maze, composes what the pairs would (all pairs: slow, below).
    _check_pair(maze, "nav_a3c_d2")
    if maze == "tiny":
        for agent in AGENTS:
            _check_pair(maze, agent)


def test_the_maze_and_agent_groups_do_not_refer_to_each_other() -> None:
    for group, other in (("maze", "agent"), ("agent", "maze")):
        for path in (CONF / group).glob("*.yaml"):
            assert "${" + other not in path.read_text(), path


@pytest.mark.slow  # by default: test_every_maze_and_every_agent_compose
@pytest.mark.parametrize("maze", maze_names())
def test_every_maze_agent_pair_composes(hydra_conf, maze: str) -> None:
    for agent in AGENTS:
        _check_pair(maze, agent)


def test_defaults_and_overrides(hydra_conf) -> None:
    cfg = _train_config(["trainer.total_steps=1234", "loss.beta_d2=3.33", "logger=tensorboard",
                         "maze.options.width=32"])
    assert (cfg.maze.name, cfg.agent.name, cfg.trainer) == ("tiny", "nav_a3c_d2", "batched")
    assert cfg.total_steps == 1234 and cfg.loss["beta_d2"] == 3.33 and cfg.logger == "tensorboard"
    assert cfg.maze.kwargs()["width"] == 32 and cfg.chunk_len == 10 and cfg.max_grad_norm == 40.0
    assert cfg.envs_per_worker == 8
    assert isinstance(cfg.lr, float) and cfg.rmsprop_eps == 1e-5 and cfg.optimizer == "adam"
    assert cfg.loss["entropy_coeff"] == 3e-2  # set by the trainer group
    assert cfg.agent.options["init"] == "orthogonal"
    assert _train_config([]).loss["beta_d2"] == 0.1  # the trainer's, not overridden by config.yaml's loss block
    a3c = _train_config(["trainer=a3c"])
    assert (a3c.chunk_len, a3c.lr, a3c.rmsprop_eps, a3c.num_workers) == (50, 2e-4, 0.1, None)
    assert a3c.optimizer == "rmsprop" and a3c.loss["entropy_coeff"] == 5e-4 and a3c.loss["beta_d2"] == 1.0
    assert _train_config(["trainer=a3c", "loss.entropy_coeff=1e-3"]).loss["entropy_coeff"] == 1e-3
    proc = _train_config(["maze=procedural"])
    assert proc.maze.kwargs()["size"] == (5, 10)


def test_experiment_static1_sets_what_learned_static_small(hydra_conf) -> None:
    cfg = _train_config(["experiment=static1"])
    assert (cfg.maze.name, cfg.agent.name, cfg.trainer) == ("static_small", "nav_a3c_d2", "batched")
    assert (cfg.total_steps, cfg.anneal_lr, cfg.loss["entropy_coeff"], cfg.loss["beta_d2"]) == (3_000_000, False, 3e-3, 0.1)
    assert cfg.agent.options["init"] == "torch"  # as its runs were
    # the command line still wins, over the experiment's values and its group choices
    nav = _train_config(["experiment=static1", "agent=nav_a3c", "trainer.total_steps=100", "maze=tiny"])
    assert (nav.maze.name, nav.agent.name, nav.total_steps, nav.loss["entropy_coeff"]) == ("tiny", "nav_a3c", 100, 3e-3)
    assert _train_config(["experiment=static1", "loss.entropy_coeff=1e-2"]).loss["entropy_coeff"] == 1e-2
    default = _train_config([])
    assert (default.anneal_lr, default.loss["entropy_coeff"]) == (True, 3e-2)  # no experiment: batched's defaults


def test_experiment_hidden_goal_sets_chunks_of_40_at_the_defaults_update_size(hydra_conf) -> None:
    cfg = _train_config(["experiment=hidden_goal"])
    assert (cfg.maze.name, cfg.agent.name, cfg.trainer, cfg.collector) == ("hidden_goal", "nav_a3c_d2", "batched", "sync")
    assert (cfg.total_steps, cfg.chunk_len, cfg.num_workers, cfg.envs_per_worker) == (1_000_000, 40, 2, 2)
    assert cfg.chunk_len * cfg.num_workers * cfg.envs_per_worker == 160  # the defaults' agent steps per update
    assert (cfg.anneal_lr, cfg.loss["entropy_coeff"], cfg.loss["beta_d2"]) == (True, 1e-2, 0.1)  # as its runs were
    assert cfg.agent.options["init"] == "torch"
    clipped = _train_config(["experiment=hidden_goal", "agent=ff_a3c", "agent.options.reward_clip=true"])
    assert (clipped.agent.name, clipped.agent.options["reward_clip"], clipped.chunk_len) == ("ff_a3c", True, 40)
    assert clipped.agent.options["init"] == "torch"  # the experiment's, over any agent's


def test_wrong_group_value_lists_choices(hydra_conf) -> None:
    with pytest.raises(ConfigCompositionException, match="nav_a3c_d2"):
        compose(config_name="config", overrides=["agent=nav_a3c_dd"])
    with pytest.raises(ConfigCompositionException):
        compose(config_name="config", overrides=["trainer.no_such_key=1"])


def test_optimizer_choice_is_validated() -> None:
    assert TrainConfig(optimizer="adam").optimizer == "adam"
    with pytest.raises(ValueError, match="trainer.optimizer must be one of 'rmsprop', 'adam'"):
        TrainConfig(optimizer="sgd")
    with pytest.raises(ValueError, match="a3c shares RMSProp"):
        TrainConfig(trainer="a3c", optimizer="adam")
