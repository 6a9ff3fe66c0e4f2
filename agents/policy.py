"""A trained agent as a policy on RAW env observations, with the same SB3-style
``predict(observation, state=None, episode_start=None, deterministic=True)`` as the
baselines, so that one harness evaluates both.

``TrainedAgent.load(run_dir)`` reads the run's ``config.json`` (observation selection:
the hyperparameters' ``SelectObservation`` env wrapper), the model and the
``VecNormalize`` statistics; any missing or unreadable file raises ``ValueError`` naming
it. Deterministic predictions go through a NumPy
copy of the actor network (PPO: the Gaussian mean clipped to [-1, 1]; SAC: tanh of the
mean), about ten times faster than ``model.predict`` for one observation; the test suite
checks it against ``model.predict``.
"""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np

from agents.config import observation_indices
from agents.envs import normalize_observation
from edt_gym import ENV_ID
from edt_gym.envs.versions import env_observation_size
from edt_gym.io import read_json
from edt_gym.observation import N_OBS, check_observations
from edt_gym.wrappers import check_indices


def _numpy_mlp(modules):
    """[(W, b) or activation name] for a torch Sequential of Linear and activations."""
    import torch.nn as nn

    layers = []
    for m in modules:
        if isinstance(m, nn.Linear):
            layers.append((m.weight.detach().cpu().numpy().astype(np.float64),
                           m.bias.detach().cpu().numpy().astype(np.float64)))
        elif isinstance(m, nn.Tanh):
            layers.append("tanh")
        elif isinstance(m, nn.ReLU):
            layers.append("relu")
        elif isinstance(m, nn.Flatten | nn.Identity):
            continue
        else:
            return None
    return layers


def _run(layers, x):
    for layer in layers:
        if layer == "tanh":
            x = np.tanh(x)
        elif layer == "relu":
            x = np.maximum(x, 0.0)
        else:
            w, b = layer
            x = x @ w.T + b
    return x


class TrainedAgent:
    """An SB3 model plus its normalisation, acting on raw EDTDeorbit-v0 observations."""

    def __init__(self, model, obs_rms=None, clip_obs: float = 10.0, epsilon: float = 1e-8,
                 obs_indices=None, name: str = "agent", fast: bool = True,
                 n_obs: int = N_OBS, action_frame: str = "current",
                 training_switch_chi_deg=0.0, observes_switch_chi: bool = False,
                 training_energy_cap_deg: float = 0.0,
                 training_cap_high_authority: bool = False,
                 training_low_authority_cap_deg: float = 0.0,
                 training_low_inclination_cap_deg: float = 0.0):
        self.model = model
        self.action_frame = action_frame
        """How the action becomes a current (``edt_gym.actions``): the training env's."""
        chi = training_switch_chi_deg
        self.training_switch_chi_deg = tuple(float(c) for c in chi) \
            if isinstance(chi, list | tuple) else float(chi)
        """[deg] the energy switch the agent was trained behind (the env's
        ``switch_chi_deg``: a number, 0 for none, or a (low, high) range). ``predict`` does
        not apply it: the campaigns fly such an agent behind
        ``agents.shield.SwitchShield``."""
        self.training_energy_cap_deg = float(training_energy_cap_deg)
        """[deg] the switch's energy cap in training (the env's ``switch_energy_cap_deg``;
        0: none): the shield flies the agent behind it unless told another."""
        self.training_cap_high_authority = bool(training_cap_high_authority)
        """Whether that cap was the high-authority one (the env's
        ``switch_energy_cap_high_authority``)."""
        self.training_low_authority_cap_deg = float(training_low_authority_cap_deg)
        """[deg] that cap's level where C_u I_max <= 1 (the env's
        ``switch_energy_cap_low_authority_deg``; 0: none)."""
        self.training_low_inclination_cap_deg = float(training_low_inclination_cap_deg)
        """[deg] that cap's level near the equator (the env's
        ``switch_energy_cap_low_inclination_deg``; 0: the same at every inclination)."""
        self.observes_switch_chi = bool(observes_switch_chi)
        """Whether its observation ends with the switch's limit (the env's
        ``observe_switch_chi``): the shield then tells it the limit it flies behind."""
        self.obs_rms = obs_rms
        self.clip_obs = float(clip_obs)
        self.epsilon = float(epsilon)
        self.n_obs = int(n_obs)
        """The raw observation's length: 14 (EDTDeorbit-v0), 21 (v1) or 22 (v1 observing
        the switch's limit)."""
        self.indices = np.asarray(check_indices(obs_indices, self.n_obs), dtype=np.int64)
        self.name = name
        self._layers = self._extract() if fast else None

    @classmethod
    def load(cls, path, best: bool = False, name: str | None = None, fast: bool = True):
        """From a run folder (``model.zip`` or, with best, ``best_model.zip``) or a model
        .zip beside its ``vecnormalize.pkl`` and ``config.json``."""
        from agents.training import algo_class

        path = Path(path)
        run_dir = path if path.is_dir() else path.parent
        model_path = path if not path.is_dir() else \
            path / ("best_model.zip" if best else "model.zip")
        config_path = run_dir / "config.json"
        if not config_path.exists() and (run_dir.parent / "config.json").exists():
            config_path = run_dir.parent / "config.json"  # a run's checkpoints/model.zip
        config = read_json(config_path, "run configuration")
        if not model_path.exists():
            raise ValueError(f"model file {model_path} does not exist")
        stem = "best_vecnormalize.pkl" if model_path.name.startswith("best") else \
            "vecnormalize.pkl"
        obs_rms, clip_obs, eps = None, 10.0, 1e-8
        if (run_dir / stem).exists():
            try:
                with open(run_dir / stem, "rb") as f:
                    vn = pickle.load(f)
            except Exception as exc:  # noqa: BLE001 - a corrupt pickle raises many types
                raise ValueError(f"normalisation file {run_dir / stem} cannot be read "
                                 f"({type(exc).__name__}: {exc})") from None
            if vn.norm_obs:
                obs_rms, clip_obs, eps = vn.obs_rms, vn.clip_obs, vn.epsilon
        try:
            model = algo_class(config["algo"]).load(model_path, device="cpu")
        except Exception as exc:  # noqa: BLE001 - a corrupt zip raises many types
            raise ValueError(f"model file {model_path} cannot be read "
                             f"({type(exc).__name__}: {exc})") from None
        label = name or f"{config['algo'].upper()} ({config_path.parent.name})"
        hp = config["hyperparams"]
        # Runs made before the zoo format kept the selection as obs_indices.
        indices = hp["obs_indices"] if "obs_indices" in hp else observation_indices(hp)
        env_kwargs = hp.get("env_kwargs") or {}
        return cls(model, obs_rms, clip_obs, eps, indices, label, fast,
                   env_observation_size(config.get("env_id", ENV_ID), env_kwargs),
                   env_kwargs.get("action_frame", "current"),
                   env_kwargs.get("switch_chi_deg", 0.0),
                   env_kwargs.get("observe_switch_chi", False),
                   env_kwargs.get("switch_energy_cap_deg", 0.0),
                   env_kwargs.get("switch_energy_cap_high_authority", False),
                   env_kwargs.get("switch_energy_cap_low_authority_deg", 0.0),
                   env_kwargs.get("switch_energy_cap_low_inclination_deg", 0.0))

    def _extract(self):
        from stable_baselines3 import PPO, SAC

        pol = self.model.policy
        try:
            if isinstance(self.model, PPO) and not pol.use_sde:
                if not pol.share_features_extractor and \
                        type(pol.pi_features_extractor).__name__ != "FlattenExtractor":
                    return None
                body = _numpy_mlp(pol.mlp_extractor.policy_net)
                head = _numpy_mlp([pol.action_net])
                return None if body is None or head is None else ("ppo", body + head)
            if isinstance(self.model, SAC) and not pol.actor.use_sde:
                body = _numpy_mlp(pol.actor.latent_pi)
                head = _numpy_mlp([pol.actor.mu])
                return None if body is None or head is None else ("sac", body + head)
        except AttributeError:
            return None
        return None

    def normalize(self, observation) -> np.ndarray:
        """(n, n_selected) normalised float32 from raw (n, N_OBS) observations."""
        o = np.asarray(observation, dtype=np.float32)[..., self.indices]
        if self.obs_rms is None:
            return o
        return normalize_observation(o, self.obs_rms, self.clip_obs, self.epsilon)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """Raw observation (14,) or (n, 14) -> (action (1,) or (n, 1) in [-1, 1], state).

        A wrong shape or a non-finite observation raises ``ValueError``; so does a
        non-finite action (a broken model), rather than reaching the env."""
        batch, single = check_observations(observation, self.n_obs)
        x = self.normalize(batch)
        if deterministic and self._layers is not None:
            kind, layers = self._layers
            y = _run(layers, x.astype(np.float64))
            action = (np.tanh(y) if kind == "sac" else np.clip(y, -1.0, 1.0)).astype(np.float32)
        else:
            action, state = self.model.predict(x, state, episode_start, deterministic)
            action = np.clip(action, -1.0, 1.0).astype(np.float32)
        if not np.all(np.isfinite(action)):
            raise ValueError(f"{self.name} returned a non-finite action for a finite "
                             "observation; the model is broken")
        return (action[0] if single else action), state
