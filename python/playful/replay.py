"""A run's replay (``--replay``, docs/viewer.md) read back with numpy."""

from __future__ import annotations

import base64
import json
import os
import zlib
from functools import cached_property
from pathlib import Path
from typing import Optional

import numpy as np

from .runs import PathLike, table

class Replay:
    """A run's replay (``--replay``, docs/viewer.md) read back: ``manifest`` (dict), ``frames``,
    ``fps``, ``columns``, ``values`` (frames x channels, float32, dequantised), ``poses``
    (frames x robot shapes x 7: position in m, then the quaternion w, x, y, z), ``series`` (the
    columns, a DataFrame with pandas, else a numpy structured array), ``matrix(name)`` (frames x
    rows x cols) and ``modes`` (the manifest's windows, ``{"start", "label"}``)."""

    def __init__(self, path: PathLike, pandas: Optional[bool] = None):
        folder = Path(path)
        if not (folder / "manifest.json").is_file() and (folder / "replay").is_dir():
            folder = folder / "replay"
        manifest_file = folder / "manifest.json"
        if not manifest_file.is_file():
            raise FileNotFoundError(f"{folder}: no manifest.json (not a replay?)")
        self.path = folder
        self._pandas = pandas
        self.manifest: dict = json.loads(manifest_file.read_text())
        m = self.manifest
        if m.get("format") != "playful-replay" or m.get("version") != 1:
            raise ValueError(f"{manifest_file}: not a playful replay of format version 1")
        self.frames: int = m["frames"]
        self.fps: float = m["fps"]
        self.columns: list[str] = m["columns"]
        self.modes: list[dict] = m["modes"]
        channels = m["channels"]
        self.values = np.zeros((self.frames, channels), dtype=np.float32)
        for k in range(m["chunks"]):
            first = k * m["chunk_frames"]
            n = min(m["chunk_frames"], self.frames - first)
            self.values[first:first + n] = self._chunk(k, n, channels)
        shapes = len(m["shapes"])
        self.poses = self.values[:, : 7 * shapes].reshape(self.frames, shapes, 7)

    def _chunk(self, index: int, frames: int, channels: int) -> np.ndarray:
        """chunk ``index`` decoded: frames x channels"""
        name = self.path / "chunks" / f"chunk_{index:06d}.js"
        text = name.read_text()
        head = f'playfulReplay.chunk({index},"'
        if not text.startswith(head):
            raise ValueError(f"{name}: not chunk {index} of a replay")
        raw = zlib.decompress(base64.b64decode(text[len(head): text.rindex('"')]))
        magic, n, c = np.frombuffer(raw, "<u4", 3)
        if magic != 0x43524C50 or n != frames or c != channels:
            raise ValueError(f"{name}: its header does not match the manifest")
        lo = np.frombuffer(raw, "<f4", c, 12).astype(np.float64)
        hi = np.frombuffer(raw, "<f4", c, 12 + 4 * c).astype(np.float64)
        levels = np.frombuffer(raw, "<u2", c, 12 + 8 * c).astype(np.float64)
        at = 12 + 10 * c
        low = np.frombuffer(raw, np.uint8, c * n, at).reshape(c, n).astype(np.int64)
        high = np.frombuffer(raw, np.uint8, c * n, at + c * n).reshape(c, n).astype(np.int64)
        # the zigzag-coded differences summed back modulo 2^16, then scaled into each range
        d = low | (high << 8)
        q = np.cumsum((d >> 1) ^ -(d & 1), axis=1) % 65536
        out = (lo[:, None] + (hi - lo)[:, None] * q / levels[:, None]).T
        # the robot shapes after the first were stored relative to it
        shapes = len(self.manifest["shapes"])
        for s in range(1, shapes):
            out[:, 7 * s: 7 * s + 3] += out[:, 0:3]
        return out

    def __repr__(self) -> str:
        return (
            f"playful.Replay({os.fspath(self.path)!r}, program={self.manifest['program']!r}, "
            f"frames={self.frames}, fps={self.fps})"
        )

    @cached_property
    def series(self):
        """the series columns of every frame"""
        at = self.manifest["layout"]["columns"]
        return table(self.values[:, at: at + len(self.columns)].astype(np.float64),
                      self.columns, self._pandas)

    def matrix(self, name: str) -> np.ndarray:
        """the brain's matrix ``name`` ("C", "A" or "M") in every frame: frames x rows x cols"""
        for k, x in enumerate(self.manifest["matrices"]):
            if x["name"] == name:
                at = self.manifest["layout"]["matrices"][k]
                size = x["rows"] * x["cols"]
                return self.values[:, at: at + size].reshape(self.frames, x["rows"], x["cols"])
        raise KeyError(f"no matrix {name!r} in this replay")


def load_replay(path: PathLike, pandas: Optional[bool] = None) -> Replay:
    """The replay in folder ``path`` (a run's folder or its replay/ folder; see
    :class:`Replay`)."""
    return Replay(path, pandas)
