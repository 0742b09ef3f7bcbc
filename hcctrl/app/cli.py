"""Command-line interface: ``hcctrl <command> [--config FILE] [--set section.key=value] ...``.

Each command lives in its own module under :mod:`hcctrl.app.commands` and provides ``HELP``,
``EXAMPLE``, ``add_arguments(parser)`` and ``run(args, config) -> int``. Invalid input of any
kind ends as one line on stderr and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings
from typing import Sequence

from hcctrl.config import load_config
from hcctrl.errors import ConfigError

# Command name -> module; the order is the order of `hcctrl --help`.
COMMANDS: dict[str, str] = {
    "report": "hcctrl.app.commands.report",
    "config": "hcctrl.app.commands.config",
    "sea": "hcctrl.app.commands.sea",
    "design": "hcctrl.app.commands.design",
    "bode": "hcctrl.app.commands.bode",
    "nyquist": "hcctrl.app.commands.nyquist",
    "rlocus": "hcctrl.app.commands.rlocus",
    "resonance": "hcctrl.app.commands.resonance",
    "simulate": "hcctrl.app.commands.simulate",
    "lower": "hcctrl.app.commands.lower",
    "sweep": "hcctrl.app.commands.sweep",
    "window": "hcctrl.app.commands.window",
}

EXIT_USAGE = 2
DESCRIPTION = ("Control design and nonlinear verification of active hydraulic heave "
               "compensators for offshore cranes.\nStart with `hcctrl report` (the design "
               "report of the embedded thesis baseline).")


class UsageError(Exception):
    """A malformed command line (unknown command or option, missing argument)."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports errors as one line and exit status 2."""

    def error(self, message: str) -> None:
        raise UsageError(f"{self.prog}: {message}")


def build_parser() -> argparse.ArgumentParser:
    """The ``hcctrl`` argument parser with every registered command."""
    parser = _Parser(prog="hcctrl", description=DESCRIPTION,
                     epilog="every command takes --config FILE and repeatable --set "
                            "section.key=value; see `hcctrl COMMAND --help`",
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name, module_name in COMMANDS.items():
        module = importlib.import_module(module_name)
        p = sub.add_parser(name, help=module.HELP, description=module.HELP,
                           epilog="example:\n  " + module.EXAMPLE,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        p.add_argument("--config", metavar="FILE",
                       help="TOML file overriding the embedded thesis baseline")
        p.add_argument("--set", dest="overrides", action="append", default=[],
                       metavar="SECTION.KEY=VALUE", help="override one config value (repeatable)")
        module.add_arguments(p)
        p.set_defaults(_module=module)
    return parser


def _show_warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
                  file=None, line: str | None = None) -> None:
    """A warning as one line on stderr, like the errors (no source location for the user)."""
    print(f"hcctrl: warning: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    with warnings.catch_warnings():  # restores the warning display after an in-process call
        warnings.showwarning = _show_warning
        return _main(argv)


def _main(argv: list[str]) -> int:
    try:
        args = build_parser().parse_args(argv)
        config = load_config(args.config, args.overrides)
        status = int(args._module.run(args, config) or 0)
        sys.stdout.flush()  # a closed pipe shows here, inside the handler, not at exit
        return status
    except BrokenPipeError:
        # The reader of stdout went away (`hcctrl simulate --json | head`): the Python
        # recipe (docs of the signal module, "Note on SIGPIPE") points stdout at devnull so
        # that the interpreter's final flush does not raise again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except ConfigError as exc:
        print(f"hcctrl: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except UsageError as exc:
        print(f"error: {exc} (see --help)", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("hcctrl: interrupted", file=sys.stderr)
        return 130
