"""Messages for the user about their input: errors, warnings and notes, with stable codes.

A `Diagnostic` is data; stages append them, the CLI prints them. Printed form:
`file:line:col: severity: message [code]` (`file: severity: message [code]` without a position).

Codes used by the reader and loader:
- `reader-error`: the text is not readable Lisp (unbalanced parentheses, bad token, `#.`, ...).
- `unreadable-file`: the file cannot be opened or is not UTF-8 text (then at the line and
  column of the first byte that is not).
- `missing-path`: a path given on the command line does not exist.
- `asd-error`: an `.asd` file has no usable `defsystem`, a component is malformed or missing, or
  systems depend on each other in a cycle.
- `missing-system`: a system that is needed is found nowhere (a warning: loading goes on).
- `duplicate-system`: two .asd files define one system; the first found is used.
- `unsupported-component`: an `.asd` component of a type an ASDF extension defines (a CFFI
  grovel file, ...): it is not loaded.
- `bad-source-registry`: the CL_SOURCE_REGISTRY variable is not in a form ASDF (and cram-sfi)
  reads.
- `file-outside-systems`: a directory given holds .asd files, and this .lisp file is in none
  of their systems (it is loaded after their files).
- `unknown-package`: a package was used but never defined; it was created automatically.
- `bad-package-form`: a malformed `defpackage` or `in-package` form.
- `nickname-conflict`: a `defpackage` nickname already names another package.
- `ignored-package-option`: a `defpackage` option cram-sfi does not use.
- `malformed-definition`: a top-level `defun`, `define-condition`, ... of the wrong shape.
- `no-lisp-files`: a directory given on the command line holds no .lisp file.
- `files-not-read` (a note): a directory of no system holds files whose names do not end in
  .lisp; they are not read (named, the first five).
- `unknown-operator`: a top-level form is headed by an operator nobody defined, of a package
  of code that is not loaded (it may be a macro): the form is skipped (a warning).
- `unknown-load-outcome`: a top-level form whose outcome depends on code that is not loaded
  (loading it forked over values of unknown shape): its effects are left out (a warning).
- `not-lisp-file`: a file given on the command line is not a Lisp source (.lisp, .lsp, .cl)
  nor an .asd file.
- `not-external`: `pkg:name` where `name` is not external in the package `pkg` (SBCL's reader
  rejects it; cram-sfi warns, with the closest external name, and goes on).

Load-time notes (explorer/notes.py, as SBCL's compiler notes):
- `undefined-operator`: an operator nobody defines called with binding forms (a misspelt macro).
- `undefined-failure-class`: a handler's type names no condition class or type.
- `undefined-retry-counter`: `do-retry`, `reset-counter` or `get-counter` of a counter no
  enclosing `with-retry-counters` binds.
- `undefined-function` (a note): a function the sources call that nobody defines.
- `compile-error` (a warning): a form that compiles into an error (signalled when reached).
- `unused-model-entry` (a warning): a model file's entry names a function the sources neither
  define nor call, or a plan they do not define.

Codes used by the analysis:
- `model-error`: a model file (cram-sfi.toml) is not valid TOML or does not fit the schema.
- `load-error`: a top-level form of the plan sources signalled while being loaded.
- `unknown-plan`, `ambiguous-plan`: `--plan NAME` names no loaded function, or several.
- `unknown-action`: `--action TYPE` names an action type no grounding rule or model plan
  performs.
- `no-plans`: `--all-plans`, and the sources define no def-cram-function.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from cram_sfi.lisp.data import Span

Severity = Literal["error", "warning", "note"]


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """One message about the input, at `span` (or about a whole `file`, or neither)."""

    severity: Severity
    code: str
    message: str
    span: Span | None = None
    file: str | None = None

    @property
    def location(self) -> str | None:
        if self.span is not None:
            return str(self.span)
        return self.file

    def __str__(self) -> str:
        prefix = f"{self.location}: " if self.location else ""
        return f"{prefix}{self.severity}: {self.message} [{self.code}]"


def error(code: str, message: str, span: Span | None = None,
          file: str | None = None) -> Diagnostic:
    """An error diagnostic; its `file` defaults to the span's file."""
    return Diagnostic("error", code, message, span, _file_of(span, file))


def warning(code: str, message: str, span: Span | None = None,
            file: str | None = None) -> Diagnostic:
    """A warning diagnostic; its `file` defaults to the span's file."""
    return Diagnostic("warning", code, message, span, _file_of(span, file))


def note(code: str, message: str, span: Span | None = None, file: str | None = None
         ) -> Diagnostic:
    """A note; its `file` defaults to the span's file."""
    return Diagnostic("note", code, message, span, _file_of(span, file))


def _file_of(span: Span | None, file: str | None) -> str | None:
    if file is None and span is not None:
        return span.file
    return file


class InputError(Exception):
    """Bad input the user must fix; carries one or more error diagnostics."""

    def __init__(self, *diagnostics: Diagnostic):
        super().__init__("\n".join(str(diagnostic) for diagnostic in diagnostics))
        self.diagnostics: tuple[Diagnostic, ...] = diagnostics
