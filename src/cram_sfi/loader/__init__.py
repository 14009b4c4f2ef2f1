"""The loader: files, directories and .asd files -> packages, top-level forms and definitions."""

from cram_sfi.loader.load import TopLevelEvaluator, load_file, load_paths
from cram_sfi.loader.model import Definition, LoadResult, SourceFile, TopLevelForm
from cram_sfi.loader.packages import apply_defpackage, apply_in_package

__all__ = ["Definition", "LoadResult", "SourceFile", "TopLevelEvaluator", "TopLevelForm",
           "apply_defpackage", "apply_in_package", "load_file", "load_paths"]
