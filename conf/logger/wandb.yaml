# TorchRL's wandb logger (torchrl.record.loggers.get_logger); options are its keywords.
kind: wandb
options: {}
