"""Console entry points; each is a thin argparse or Hydra front end."""
