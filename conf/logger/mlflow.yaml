# TorchRL's mlflow logger (torchrl.record.loggers.get_logger); options are its keywords.
kind: mlflow
options: {}
