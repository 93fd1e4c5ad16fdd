# TorchRL's tensorboard logger (torchrl.record.loggers.get_logger); options are its keywords.
kind: tensorboard
options: {}
