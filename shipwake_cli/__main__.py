"""``python -m shipwake_cli``: the same as the ``shipwake`` command."""

from shipwake_cli.cli.app import main

if __name__ == "__main__":  # not when a spawned helper process imports this module
    raise SystemExit(main())
