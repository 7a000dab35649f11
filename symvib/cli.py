"""The ``symvib`` command: a thin front end over the library.

``symvib derive [MODEL]`` prints the derivation of a standard model (the seed's
damped spring-mass system of Fig. 3 by default); ``symvib models`` lists them.
Errors on bad input print one line on stderr and exit with status 2.
"""

from __future__ import annotations

import argparse
import sys
from fractions import Fraction

from .derivation import derive
from .errors import SymvibError, SymvibTypeError
from .models import MODELS, get_model

__all__ = ["main"]

_FORMATS = ("text", "latex", "markdown", "json")


def _number(text: str) -> Fraction:
    """An exact number from a decimal or fraction literal (never ``eval``)."""
    try:
        return Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        raise argparse.ArgumentTypeError(
            f"expected a number such as 0.01 or 1/2, got {text!r}"
        ) from None


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="symvib", description="Symbolic derivations for mechanical vibration."
    )
    commands = parser.add_subparsers(dest="command", required=True)
    d = commands.add_parser("derive", help="derive a model step by step")
    d.add_argument("model", nargs="?", default="damped",
                   help=f"a standard model ({', '.join(MODELS)}); default: damped (Fig. 3)")
    d.add_argument("--x0", type=_number, help="initial displacement (a number)")
    d.add_argument("--v0", type=_number, help="initial velocity (a number)")
    d.add_argument("--format", choices=_FORMATS, default="text")
    d.add_argument("-o", "--output", help="write to FILE instead of standard output")
    commands.add_parser("models", help="list the standard models")
    return parser


def _render(derivation, fmt: str) -> str:
    return {
        "text": derivation.to_text,
        "latex": derivation.to_latex,
        "markdown": derivation.to_markdown,
        "json": derivation.to_json,
    }[fmt]()


def _derive(args) -> str:
    if args.model.endswith(".toml"):
        raise SymvibTypeError(
            f"model files such as {args.model!r} are not supported yet; "
            f"choose one of the standard models: {', '.join(MODELS)}"
        )
    entry = get_model(args.model)
    conditions = {name: value for name, value in (("x0", args.x0), ("v0", args.v0))
                  if value is not None}
    derivation = derive(entry.build(), **conditions)
    title = f"{entry.title} ({entry.figure})"
    return f"{title}\n\n{_render(derivation, args.format)}" if args.format == "text" \
        else _render(derivation, args.format)


def _models(_args) -> str:
    width = max(map(len, MODELS))
    return "\n".join(f"{name:<{width}}  {e.figure:<8} {e.title}" for name, e in MODELS.items())


def main(argv: list[str] | None = None) -> int:
    """Run the command; return the exit status."""
    args = _parser().parse_args(argv)
    try:
        text = {"derive": _derive, "models": _models}[args.command](args)
    except SymvibError as exc:
        print(f"symvib: error: {exc}", file=sys.stderr)
        return 2
    if getattr(args, "output", None):
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
