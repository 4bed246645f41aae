"""Writes python/stbn/__init__.pyi from __init__.py: every public signature, no bodies.

    python3 python/tools/stubs.py python/stbn/__init__.py python/stbn/__init__.pyi
"""
import ast, sys
src = open(sys.argv[1]).read()
tree = ast.parse(src)
out = ['"""Type stubs of the stbn package (signatures of stbn/__init__.py)."""', "",
       "from typing import Any, Callable, Dict, NamedTuple, Optional, Sequence, Tuple, Union",
       "", "import numpy as np", "",
       "__version__: str", "",
       "class Vectors(NamedTuple):", "    values: np.ndarray", "    trace: Dict[str, Any]", "",
       "ProgressArg = Union[None, bool, Callable[[int, int, Optional[str]], Any]]", ""]
for node in tree.body:
    if isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
        node.body = [ast.Expr(ast.Constant(...))]
        node.decorator_list = []
        out.append(ast.unparse(node))
        out.append("")
open(sys.argv[2], "w").write("\n".join(out))
