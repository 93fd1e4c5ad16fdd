#!/usr/bin/env bash
# The GPU check, on a machine with a CUDA GPU (at most about 8 minutes):
#   1. a virtual environment .venv-gpu with the CUDA build of the pinned torch, then navrl;
#   2. the tests that touch trainer.device (on the GPU now, not skipped);
#   3. navrl-bench model (every agent's learner and acting rates, CPU and CUDA);
#   4. navrl-bench train: the batched trainer with trainer.device=cuda and
#      trainer.num_workers = cores - 1, beside the same on the CPU learner;
#   5. one summary line.
# Results go to $OUT (default benchmarks/results/device/). Wheels: TORCH_INDEX_URL
# (default PyTorch's CUDA 12.8 index) or, offline, PIP_FIND_LINKS=<folder of wheels>.
# Rendering stays on EGL (the NVIDIA driver's EGL where it has one).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-benchmarks/results/device}
mkdir -p "$out"
export MUJOCO_GL=egl PYTHONUNBUFFERED=1
start=$(date +%s)
torch_version=$(python3 - <<'EOF'
import re, pathlib
text = pathlib.Path("pyproject.toml").read_text()
print(re.search(r'"torch==([^"]+)"', text).group(1))
EOF
)
python=${PYTHON:-python3.11}
command -v "$python" >/dev/null 2>&1 || python=python3
[ -d .venv-gpu ] || "$python" -m venv .venv-gpu
. .venv-gpu/bin/activate
pip install -q --upgrade pip
pip install -q "torch==${torch_version}" --index-url "${TORCH_INDEX_URL:-https://download.pytorch.org/whl/cu128}" \
  || pip install -q "torch==${torch_version}"
pip install -q -e ".[test]"
python -c "import torch; assert torch.cuda.is_available(), 'torch sees no CUDA device'; print(torch.__version__, torch.cuda.get_device_name())"

cores=$(python -c "import os; print(os.cpu_count())")
workers=$((cores > 1 ? cores - 1 : 1))
python -m pytest -q tests/train/test_trainers.py -k "device" 2>&1 | tee "$out/tests.log"
navrl-bench model --agents nav_a3c_d2 ff_a3c --out "$out/model.json" > "$out/model.log"
navrl-bench train --trainers batched --maze static_small --steps 6000 --repeats 1 \
  trainer.device=cuda "trainer.num_workers=${workers}" --out "$out/train_cuda.json" > "$out/train_cuda.log"
navrl-bench train --trainers batched --maze static_small --steps 6000 --repeats 1 \
  trainer.device=cpu "trainer.num_workers=${workers}" --out "$out/train_cpu.json" > "$out/train_cpu.log"

python - "$out" "$start" <<'EOF'
import json, sys, time
from pathlib import Path
out, start = Path(sys.argv[1]), float(sys.argv[2])
model = json.loads((out / "model.json").read_text())
cuda, cpu = (json.loads((out / f"train_{d}.json").read_text())["trainers"]["batched"] for d in ("cuda", "cpu"))
learner = model.get("cuda", {}).get("nav_a3c_d2", {}).get("train_frames_per_s")
print(f"device_check: {model.get('cuda_device', 'no CUDA')} | nav_a3c_d2 learner {learner} frames/s on CUDA | "
      f"batched static_small, {cuda['env_processes']} workers: {cuda['agent_steps_per_s']} agent steps/s with the "
      f"CUDA learner, {cpu['agent_steps_per_s']} with the CPU learner (raw env {cuda['env_agent_steps_per_s']}) | "
      f"{time.time() - start:.0f} s")
EOF
