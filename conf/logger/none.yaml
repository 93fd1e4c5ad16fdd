# TorchRL logger off: only curve.csv and summary.json.
kind: ''
options: {}
