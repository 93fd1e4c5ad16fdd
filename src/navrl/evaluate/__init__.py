"""Evaluation of a trained agent: the paper's metrics, figures and videos (SPEC section 6)."""
