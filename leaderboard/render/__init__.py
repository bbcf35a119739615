"""The leaderboard's renderers, one module each (as ``optuna/visualization/`` has one per plot):

- :mod:`._table`: the terminal table (rich);
- :mod:`._markdown`: the Markdown board (docs/LEADERBOARD.md);
- :mod:`._html`: the static HTML page, with its inline CSS and scripts;
- :mod:`._json`: the rows and the committed board as JSON, and reading that board back;
- :mod:`._common`: what they share: selecting and ordering a task's rows, formatting numbers,
  marking a column's best value, placing figures, the peer benchmark's published boards.

Their public functions are imported from :mod:`fuzzygym.leaderboard.report`.
"""
