"""``python -m vibcli`` runs the ``vib`` command."""

from vibcli.cli import main

main()
