"""``python -m shipwake_cli``: the same as the ``shipwake`` command."""

from shipwake_cli.cli.app import entry

if __name__ == "__main__":  # not when a spawned helper process imports this module
    entry()
