"""The ``adrrt`` subcommands: for each, its arguments (``add_<name>_arguments``) and what it does
(``<name>_command``, which returns the exit code). ``adrrt run`` is ``sim.command``'s; ``cli`` puts them
together."""
