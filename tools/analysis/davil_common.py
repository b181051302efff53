"""What the analysis scripts share, written once: the objects (from models/objects/, as the C++
side finds them), Table I's order of them, the episode CSV's booleans and reading a CSV."""
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OBJECTS = sorted(f[:-4] for f in os.listdir(os.path.join(HERE, "..", "..", "models", "objects")) if f.endswith(".xml"))
TABLE_I_ORDER = ["chair", "monitor", "laptop", "stockpot", "stool", "crate"]  # the paper's Table I
assert sorted(TABLE_I_ORDER) == OBJECTS, "Table I's objects are not models/objects/: %s" % OBJECTS


def boolean(value):
    """An episode CSV boolean (the C++ writes 0/1; true/false are read too). Anything else raises."""
    v = str(value).strip().lower()
    if v in ("1", "true"):
        return True
    if v in ("0", "false"):
        return False
    raise ValueError("'%s' is not a boolean (0/1)" % value)


def read_rows(path):
    """Every row of a CSV file with a header, as dicts."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


if __name__ == "__main__":  # a module; run as a script it says what it is
    print(__doc__.strip())
