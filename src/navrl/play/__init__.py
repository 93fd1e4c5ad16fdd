"""Human play (``navrl-play``): a person plays a maze under the agent's rules, and the episodes become references.

``controls`` maps held keys to the agent's 8 actions, ``record`` writes and reads
the recorded episodes (and replays them through the env), ``game`` is the pygame
loop. Only ``game`` imports pygame.
"""
