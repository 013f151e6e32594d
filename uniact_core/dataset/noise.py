"""The paper's model of low-quality references (supplement "Robustness analysis").

X~ = X + n_base + n_burst + n_jitter, with
* n_base ~ N(0, 0.01^2) on every frame and dimension (sensor noise);
* bursts: each frame starts one with p = 0.05; it lasts 8–20 frames, hits a random subset of
  dimensions and is temporally correlated (a smooth bump scaled by N(0, 0.1^2) per dimension);
* jitter: p = 0.001 per dimension per frame, N(0, 0.3^2) spikes.
``scale`` multiplies every sigma (the ×1…×8 sweep of the paper's robustness figure).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uniact_core.motion import MotionClip


@dataclass(frozen=True)
class NoiseModel:
    sigma_base: float = 0.01
    p_burst: float = 0.05
    sigma_burst: float = 0.1
    burst_frames: tuple[int, int] = (8, 20)
    p_jitter: float = 0.001
    sigma_jitter: float = 0.3
    scale: float = 1.0

    def sample(self, shape: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
        n, d = shape
        noise = rng.normal(0.0, self.sigma_base * self.scale, size=shape)
        for start in np.flatnonzero(rng.random(n) < self.p_burst):
            length = int(rng.integers(self.burst_frames[0], self.burst_frames[1] + 1))
            dims = rng.random(d) < rng.uniform(0.1, 0.5)
            if not dims.any():
                dims[rng.integers(d)] = True
            stop = min(n, start + length)
            # A Hann bump: bursts rise and fall smoothly, like a marker swap, not white noise.
            bump = np.hanning(length + 2)[1:-1][: stop - start]
            amplitude = rng.normal(0.0, self.sigma_burst * self.scale, size=int(dims.sum()))
            noise[start:stop, dims] += bump[:, None] * amplitude[None, :]
        spikes = rng.random(shape) < self.p_jitter
        noise[spikes] += rng.normal(0.0, self.sigma_jitter * self.scale, size=int(spikes.sum()))
        return noise

    def apply(self, clip: MotionClip, rng: np.random.Generator) -> MotionClip:
        noisy = clip.dof_pos + self.sample(clip.dof_pos.shape, rng)
        meta = {**clip.meta, "noise_scale": self.scale}
        return MotionClip(noisy, clip.fps, root_pos=clip.root_pos, root_quat=clip.root_quat, meta=meta)
