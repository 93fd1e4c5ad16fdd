# TorchRL's csv logger (torchrl.record.loggers.get_logger); options are its keywords.
kind: csv
options: {}
