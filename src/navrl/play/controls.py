"""Held keys to the agent's 8 actions (``navrl.envs.actions.ACTION_NAMES``).

Keys, by pygame's key names:

=====================  ==============================
forward / backward     ``w`` or ``up`` / ``s`` or ``down``
look left / right      ``a`` or ``left`` / ``d`` or ``right``
strafe left / right    ``q`` / ``e``, or shift with a look key
forward + look         forward held with a look key
=====================  ==============================

Opposite keys held together cancel. No movement key held is no action: the game
then waits (its clock stops), so every step a person takes is one of the agent's
actions (:mod:`navrl.play.game`).
"""

from __future__ import annotations

from collections.abc import Iterable

from navrl.envs.actions import ACTION_NAMES

#: pygame key name -> control.
KEY_CONTROLS: dict[str, str] = {
    "w": "forward", "up": "forward",
    "s": "backward", "down": "backward",
    "a": "left", "left": "left",
    "d": "right", "right": "right",
    "q": "strafe_left", "e": "strafe_right",
    "left shift": "shift", "right shift": "shift",
}
ACTION = {name: i for i, name in enumerate(ACTION_NAMES)}


def controls(key_names: Iterable[str]) -> frozenset[str]:
    """The controls that held keys (pygame key names) press; other keys are ignored."""
    return frozenset(KEY_CONTROLS[k] for k in key_names if k in KEY_CONTROLS)


def action_for(held: Iterable[str]) -> int | None:
    """The action for a set of held controls (see the module table), or ``None`` for none."""
    held = frozenset(held)
    move = ("forward" in held) - ("backward" in held)  # +1, 0 or -1
    look = ("left" in held) - ("right" in held)  # +1 left, -1 right
    strafe = ("strafe_left" in held) - ("strafe_right" in held)
    if "shift" in held and look:  # shift turns the look keys into strafing
        strafe, look = strafe + look, 0
        strafe = max(-1, min(1, strafe))
    if move > 0 and look:
        return ACTION["forward_look_left" if look > 0 else "forward_look_right"]
    if strafe:
        return ACTION["strafe_left" if strafe > 0 else "strafe_right"]
    if move:
        return ACTION["forward" if move > 0 else "backward"]
    if look:
        return ACTION["look_left" if look > 0 else "look_right"]
    return None
