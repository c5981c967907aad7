"""The `ied` subcommands, one module each; `ied.cli` finds them by name and each exposes
`register(subparsers)`. Nothing outside this package and `ied.cli` imports them."""

__all__: list[str] = []
