"""Running episodes: the termination rule, the recorder and the loop.

* :mod:`navsim.episode.termination`: when an episode ends (goal, time limit, stuck), a pure
  function of the progress so far;
* :mod:`navsim.episode.recorder`: the rows an episode records and the tables built from them;
* :mod:`navsim.episode.loop`: :class:`Episode`, step by step (as the Gym env drives it);
* :mod:`navsim.episode.run`: :func:`run_episode`, one episode to its end;
* :mod:`navsim.episode.observe`: what an observer (the renderer) is shown;
* :mod:`navsim.episode.state`: what an episode remembers between periods, in one array;
* :mod:`navsim.episode._kernel`: the compiled control period (numba; imported on first use).
"""

from navsim.episode.loop import Episode
from navsim.episode.observe import Observer, Snapshot
from navsim.episode.run import run_episode

__all__ = ["Episode", "Observer", "Snapshot", "run_episode"]
