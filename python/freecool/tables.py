"""Groups of a freecool result file as Python objects: a `Table` maps dataset names to numpy
arrays (time series and the like), carries the group's attributes and its subgroups, and is
read whole when the file is opened, so that no HDF5 handle stays open."""
from collections.abc import Mapping

import numpy as np

# Attributes HDF5 uses for dimension scales: structure, not results.
_DIMENSION_SCALE_ATTRIBUTES = {"DIMENSION_LIST", "REFERENCE_LIST", "CLASS", "NAME", "DIMENSION_LABELS"}


def decode(value):
    """An HDF5 attribute or dataset value as plain Python/numpy: bytes become str, arrays of
    byte strings become numpy str arrays, numpy scalars become Python numbers."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.dtype.kind in "SO":
        items = [v.decode() if isinstance(v, bytes) else v for v in value.ravel()]
        if all(isinstance(v, str) for v in items):
            return np.array(items, dtype=str).reshape(value.shape)
        return value
    if isinstance(value, np.generic):
        return value.item()
    return value


def attributes(node):
    """The attributes of an h5py group or dataset as a dict (dimension-scale bookkeeping left out)."""
    result = {}
    for name, value in node.attrs.items():
        if name in _DIMENSION_SCALE_ATTRIBUTES:
            continue
        result[name] = decode(value)
    return result


class Table(Mapping):
    """Named numpy arrays of one HDF5 group. `table["tau"]` or `table.tau` is a dataset,
    `table.attrs` the group's attributes, `table.dataset_attrs["tau"]` a dataset's own
    attributes (its description or units), `table.groups` the subgroups (Tables too);
    `table["a/b"]` reaches into subgroups, and `table.path` is the group's path in the file.
    Attribute access works for every name that is not one of these or a Mapping method."""

    def __init__(self, path, arrays=None, attrs=None, dataset_attrs=None, groups=None):
        self.path = path
        self._arrays = dict(arrays or {})
        self.attrs = dict(attrs or {})
        self.dataset_attrs = dict(dataset_attrs or {})
        self.groups = dict(groups or {})

    def __getitem__(self, key):
        head, _, rest = key.partition("/")
        if not rest:
            if head in self._arrays:
                return self._arrays[head]
            if head in self.groups:
                return self.groups[head]
            raise KeyError("%s has no dataset or group %r (it has: %s)" % (self.path or "/", key, ", ".join(self.names()) or "nothing"))
        if head not in self.groups:
            raise KeyError("%s has no group %r (groups: %s)" % (self.path or "/", head, ", ".join(sorted(self.groups)) or "none"))
        return self.groups[head][rest]

    def __getattr__(self, key):
        if key.startswith("_"):
            raise AttributeError(key)
        try:
            return self.__getitem__(key)
        except KeyError as error:
            raise AttributeError(str(error)) from None

    def __contains__(self, key):
        try:
            self.__getitem__(key)
        except KeyError:
            return False
        return True

    def __iter__(self):
        return iter(self._arrays)

    def __len__(self):
        return len(self._arrays)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._arrays) | set(self.groups))

    def names(self):
        return sorted(self._arrays) + sorted(g + "/" for g in self.groups)

    def __repr__(self):
        return "Table(%r: %s)" % (self.path or "/", ", ".join(self.names()))


def read_table(group, skip=()):
    """The h5py group as a Table, every dataset read and every subgroup too, except the
    subgroups named in `skip` (left for lazy readers such as snapshots)."""
    import h5py

    arrays, dataset_attrs, groups = {}, {}, {}
    for name, node in group.items():
        if isinstance(node, h5py.Dataset):
            arrays[name] = decode(node[()])
            own = attributes(node)
            if own:
                dataset_attrs[name] = own
        elif isinstance(node, h5py.Group) and name not in skip:
            groups[name] = read_table(node)
    return Table(group.name, arrays, attributes(group), dataset_attrs, groups)
