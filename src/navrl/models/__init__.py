"""The paper's agents as TorchRL TensorDictModules (SPEC section 3)."""

from __future__ import annotations

from navrl.models.agents import AGENTS, Agent, AgentConfig, agent_config, make_agent
from navrl.models.cores import make_lstm_core, make_nav_core
from navrl.models.encoder import ConvEncoder, make_encoder
from navrl.models.heads import DepthHead, LoopClosureHead, RewardPredictionHead

__all__ = [
    "AGENTS",
    "Agent",
    "AgentConfig",
    "ConvEncoder",
    "DepthHead",
    "LoopClosureHead",
    "RewardPredictionHead",
    "agent_config",
    "make_agent",
    "make_encoder",
    "make_lstm_core",
    "make_nav_core",
]
