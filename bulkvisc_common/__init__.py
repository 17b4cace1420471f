"""Plumbing shared by ``closures``, ``micro`` and ``macro`` (ARCHITECTURE.md §1).

Nothing here knows any physics. Modules:

atomic
    Atomic file output (temporary name in the destination folder, then rename), honouring the
    user's umask; free space checked first, a full disk reported as an output error (exit 5).
provenance
    Package version, git revision, host, date: the record every result file carries.
jsonio
    Conversion of results to JSON-safe values (NumPy scalars and arrays, non-finite floats as
    ``null``) and strict dumping (never bare ``NaN``/``Infinity``).
errors
    The error base classes (carrying any partial result) and the mapping from error class to
    command-line exit code.
schema
    A declarative input schema (field, unit, range, choices, default) that reports every error
    at once with its key path.
yamlio
    The one YAML reader: YAML 1.2 floats (``1e-6``), duplicate keys, non-string keys, alias
    bombs, absurd nesting and binary files refused.
cli
    The command-line framework: declared sub-commands and options (:class:`cli.CommandLine`),
    one error-to-exit-code mapping, one JSON object with ``--json`` (usage errors included),
    SIGTERM handled like Ctrl-C and a second interrupt exiting at once, ``python -m`` entries
    (:func:`cli.entry`).
progress
    Progress on stderr: a bar on a terminal, a plain line every 10 s otherwise, ETA from wall
    time per unit of work.
limits
    Estimates of memory and time refused beyond a stated limit (``--force`` lifts it); input
    files read with a size limit.
stats
    The one pooling of independent estimates with standard errors: inverse-variance mean,
    Birge-widened by their scatter.

This package imports none of ``closures``, ``micro`` or ``macro``.
"""
