"""The project's commands (``scripts/*.py`` and the console entry points) over the leaderboard:
one module per command, its ``main(argv)`` the command."""
