"""`python3 -m freecool export --gsd DIR [--output FILE]`: the particle snapshots of a run
folder as a GSD trajectory (also run by `freecool export`). Exit status as the freecool
command's: 0 success, 2 bad input (naming what is wrong), 1 a failure while writing."""
import argparse
import sys

from .gsd_export import ExportError, export_gsd


def parser():
    main = argparse.ArgumentParser(prog="freecool", description="freecool's Python tools")
    commands = main.add_subparsers(dest="command", required=True)
    export = commands.add_parser("export", help="write a run folder's particle snapshots in a standard format",
                                 description="Write the particle snapshots of DIR/particles.h5 as a trajectory file.")
    export.add_argument("directory", metavar="DIR", help="run folder holding particles.h5")
    export.add_argument("--gsd", action="store_true", required=True,
                        help="GSD trajectory (HOOMD schema; freud, OVITO, MDAnalysis), one frame per snapshot")
    export.add_argument("--output", metavar="FILE", help="output file (default DIR/particles.gsd)")
    return main


def main(argv=None):
    arguments = parser().parse_args(argv)
    try:
        written = export_gsd(arguments.directory, arguments.output)
    except (ExportError, ImportError) as error:
        print("freecool: error: %s" % error, file=sys.stderr)
        return 2
    except Exception as error:  # noqa: BLE001 - the status tells a failed run from bad input
        print("freecool: export failed: %s" % error, file=sys.stderr)
        return 1
    print("wrote %s" % written)
    return 0


if __name__ == "__main__":
    sys.exit(main())
