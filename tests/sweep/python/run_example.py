"""Runs one example of sweep/python/examples and checks the figure it writes.

    run_example.py EXAMPLE.py FIGURE.png

The example is run as a user runs it (python3 EXAMPLE.py FIGURE.png); it must
exit 0 and leave FIGURE.png as a non-empty PNG file.
"""

import os
import subprocess
import sys

example, figure = sys.argv[1], sys.argv[2]
if os.path.exists(figure):
    os.remove(figure)
os.makedirs(os.path.dirname(os.path.abspath(figure)), exist_ok=True)
done = subprocess.run([sys.executable, example, figure])
if done.returncode != 0:
    sys.exit(f"{example} exited {done.returncode}")
if not os.path.isfile(figure) or os.path.getsize(figure) == 0:
    sys.exit(f"{example} wrote no figure at {figure}")
with open(figure, "rb") as png:
    if png.read(8) != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{figure} is not a PNG file")
print(f"{example}: {figure}, {os.path.getsize(figure)} bytes")
