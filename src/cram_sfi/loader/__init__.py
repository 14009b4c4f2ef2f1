"""The loader: files, directories and .asd files -> packages, top-level forms and definitions."""

from cram_sfi.loader.load import load_paths
from cram_sfi.loader.model import Definition, LoadResult, SourceFile, TopLevelForm
from cram_sfi.loader.packages import apply_defpackage, apply_in_package

__all__ = ["Definition", "LoadResult", "SourceFile", "TopLevelForm", "apply_defpackage",
           "apply_in_package", "load_paths"]
