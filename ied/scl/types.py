"""The type of a data-set member, worked out from the DataTypeTemplates.

An FCDA names a data object or attribute and a functional constraint; its value in GOOSE
allData (or an SV data set) is the DA's basic type, or a structure of every attribute of
that FC below the named object, in template order (IEC 61850-8-1 mapping). `TypeNode` keeps
that tree, with the SCL bType and the MMS `Data` type name `ied.data` uses.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ied.scl.errors import SclError
from ied.scl.index import SclIndex, ln_key
from ied.scl.model import DaDef, DoType, Fcda, SdoDef

# SCL basic type -> MMS Data type name (IEC 61850-8-1 Ed.2, table of basic types).
DATA_TYPE_OF_BTYPE: dict[str, str] = {
    "BOOLEAN": "boolean",
    **{t: "integer" for t in ("INT8", "INT16", "INT24", "INT32", "INT64", "INT128", "Enum")},
    **{t: "unsigned" for t in ("INT8U", "INT16U", "INT24U", "INT32U")},
    "FLOAT32": "float32", "FLOAT64": "float64",
    **{t: "bit-string" for t in ("Dbpos", "Tcmd", "Quality", "Check", "TrgOps", "OptFlds",
                                 "SvOptFlds", "LogOptFlds")},
    "Timestamp": "utc-time", "EntryTime": "binary-time",
    **{t: "visible-string" for t in ("VisString32", "VisString64", "VisString65",
                                     "VisString129", "VisString255", "ObjRef", "Currency")},
    **{t: "octet-string" for t in ("Octet64", "Octet6", "Octet16", "EntryID")},
    "Unicode255": "mMSString",
    "Struct": "structure", "PhyComAddr": "structure",
}

_INDEXED = re.compile(r"(.+)\((\d+)\)")


@dataclass(frozen=True, slots=True)
class TypeNode:
    """One node of a member's type: a basic attribute, or a structure of named children."""

    name: str
    b_type: str                      # SCL bType; "Struct" also for DO/SDO-level members
    data_type: str                   # MMS Data type name, as in ied.data
    type_id: str | None = None       # DAType/EnumType/DOType id, when there is one
    children: tuple[TypeNode, ...] = ()

    def child_path(self, names: list[str]) -> tuple[tuple[int, ...], TypeNode] | None:
        """Component indices of a sub-attribute below this node, e.g. ['stVal'] -> (0,)."""
        node, path = self, []
        for name in names:
            idx = next((i for i, c in enumerate(node.children) if c.name == name), None)
            if idx is None:
                return None
            path.append(idx)
            node = node.children[idx]
        return tuple(path), node


class TypeResolver:
    """Resolves FCDA types against one document's templates; caches per DOType and fc."""

    def __init__(self, index: SclIndex) -> None:
        self.index = index
        self._do_cache: dict[tuple[str, str, str], TypeNode | None] = {}
        self._active: set[tuple[str, str]] = set()

    def fcda_type(self, ied: str, fcda: Fcda) -> TypeNode:
        """The type of one FCDA of a data set of IED `ied`; SclError if it does not resolve."""
        where = fcda_text(fcda)
        if fcda.ld_inst is None or fcda.ln_class is None:
            raise self._error(fcda, f"FCDA {where} lacks ldInst or lnClass")
        key = ln_key(ied, fcda.ld_inst, fcda.prefix, fcda.ln_class, fcda.ln_inst)
        ln = self.index.lns.get(key)
        if ln is None:
            raise self._error(fcda, f"FCDA {where}: no LN {key.ln_name()} in {ied}/{key.ld_inst}")
        lt = self.index.lnode_types.get(ln.ln_type)
        if lt is None:
            raise self._error(fcda, f"FCDA {where}: lnType {ln.ln_type!r} is not defined")
        if fcda.do_name is None:
            children = tuple(node for do in lt.dos
                             if (node := self._do_node(do.name, do.type, fcda.fc)) is not None)
            if not children:
                raise self._error(fcda, f"FCDA {where}: LN has no data with FC {fcda.fc}")
            return TypeNode(key.ln_name(), "Struct", "structure", lt.id, children)
        do_parts = fcda.do_name.split(".")
        do_name = _strip_index(do_parts[0])
        do = next((d for d in lt.dos if d.name == do_name), None)
        if do is None:
            raise self._error(fcda, f"FCDA {where}: {lt.id} has no DO {do_name!r}")
        do_type = self._do_type(fcda, do.type, where)
        for sdo_name in map(_strip_index, do_parts[1:]):
            sdo = next((c for c in do_type.children
                        if isinstance(c, SdoDef) and c.name == sdo_name), None)
            if sdo is None:
                raise self._error(fcda, f"FCDA {where}: {do_type.id} has no SDO {sdo_name!r}")
            do_type = self._do_type(fcda, sdo.type, where)
        if fcda.da_name is None:
            node = self._do_node(do_parts[-1], do_type.id, fcda.fc)
            if node is None:
                raise self._error(fcda, f"FCDA {where}: no attribute with FC {fcda.fc}")
            return node
        return self._da_path(fcda, do_type, fcda.da_name.split("."), where)

    # --- internals -------------------------------------------------------------------------

    def _error(self, fcda: Fcda, message: str) -> SclError:
        return SclError(message, file=self.index.doc.source, line=fcda.line, element="FCDA")

    def _do_type(self, fcda: Fcda, type_id: str, where: str) -> DoType:
        dt = self.index.do_types.get(type_id)
        if dt is None:
            raise self._error(fcda, f"FCDA {where}: DOType {type_id!r} is not defined")
        return dt

    def _do_node(self, name: str, do_type_id: str, fc: str) -> TypeNode | None:
        """All attributes of FC `fc` below a DO/SDO, as a structure; None if there are none."""
        key = (name, do_type_id, fc)
        if (do_type_id, fc) in self._active:  # a DOType that contains itself
            return None
        if key not in self._do_cache:
            self._active.add((do_type_id, fc))
            dt = self.index.do_types.get(do_type_id)
            children: list[TypeNode] = []
            for child in () if dt is None else dt.children:
                if isinstance(child, SdoDef):
                    node = self._do_node(child.name, child.type, fc)
                    if node is not None:
                        children.append(node)
                elif child.fc == fc:
                    children.append(self._da_node(child))
            self._active.discard((do_type_id, fc))
            self._do_cache[key] = (TypeNode(name, "Struct", "structure", do_type_id,
                                            tuple(children)) if children else None)
        return self._do_cache[key]

    def _da_node(self, da: DaDef, indexed: bool = False, depth: int = 0) -> TypeNode:
        if da.count not in (0, "0") and not indexed:
            element = self._da_node(da, indexed=True, depth=depth)
            return TypeNode(da.name, da.b_type, "array", da.type, (element,))
        data_type = DATA_TYPE_OF_BTYPE.get(da.b_type, "structure" if da.type else "unknown")
        children: tuple[TypeNode, ...] = ()
        at = self.index.da_types.get(da.type or "") if da.b_type == "Struct" else None
        if at is not None and depth < 16:
            children = tuple(self._da_node(bda, depth=depth + 1) for bda in at.bdas)
        return TypeNode(da.name, da.b_type, data_type, da.type, children)

    def _da_path(self, fcda: Fcda, do_type: DoType, names: list[str], where: str) -> TypeNode:
        first, indexed = _split_index(names[0])
        da = next((c for c in do_type.children
                   if isinstance(c, DaDef) and c.name == first), None)
        if da is None:
            sdo = next((c for c in do_type.children
                        if isinstance(c, SdoDef) and c.name == first), None)
            if sdo is None:
                raise self._error(fcda, f"FCDA {where}: {do_type.id} has no DA {first!r}")
            # Ed. 1 tools put a sub-data object (an array element, phsAHar(3)) in daName
            sub = self._do_type(fcda, sdo.type, where)
            if len(names) > 1:
                return self._da_path(fcda, sub, names[1:], where)
            node = self._do_node(first, sub.id, fcda.fc)
            if node is None:
                raise self._error(fcda, f"FCDA {where}: no attribute with FC {fcda.fc}")
            return node
        if da.fc != fcda.fc:
            raise self._error(fcda, f"FCDA {where}: DA {first!r} has FC {da.fc}, not {fcda.fc}")
        node = self._da_node(da, indexed=indexed)
        for name in names[1:]:
            bare, indexed = _split_index(name)
            if node.data_type == "array":
                node = node.children[0]
            found = node.child_path([bare])
            if found is None:
                raise self._error(fcda, f"FCDA {where}: {node.type_id or node.name} has no "
                                        f"attribute {bare!r}")
            node = found[1]
            if indexed and node.data_type == "array":
                node = node.children[0]
        return node


def _split_index(name: str) -> tuple[str, bool]:
    m = _INDEXED.fullmatch(name)
    return (m.group(1), True) if m else (name, False)


def _strip_index(name: str) -> str:
    return _split_index(name)[0]


def fcda_text(f: Fcda) -> str:
    """'LD/LN.DO.DA[FC]' for messages and JSON."""
    ln = f"{f.prefix}{f.ln_class or '?'}{f.ln_inst or ''}"
    data = ".".join(p for p in (f.do_name, f.da_name) if p)
    return f"{f.ld_inst or '?'}/{ln}{'.' + data if data else ''}[{f.fc}]"
