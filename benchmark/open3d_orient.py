"""Open3D's orientation as a child task of orientation_benchmark.

Usage: /usr/bin/python3 open3d_orient.py K IN OUT   (Debian: python3-open3d)

IN is the benchmark's input file: a uint64 count, then x y z nx ny nz doubles per
point. Runs PointCloud.orient_normals_consistent_tangent_plane(K) on these points
and unoriented normals (the benchmark passes MST's k) and answers like the C++
children: OUT holds "seconds memory_kB unoriented", OUT.signs one signed char
per point (+1 normal kept, -1 flipped). Memory is measured as in the C++
children: free heap pages released, peak resident set reset through
/proc/self/clear_refs once the input is loaded, then VmHWM after the call minus
VmRSS before it, so neither the interpreter nor the open3d module nor the input
count.
"""

import ctypes
import sys
import time

import numpy as np
import open3d as o3d


def status_kb(name):
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith(name + ":"):
                return int(line.split()[1])
    raise RuntimeError(name + " not in /proc/self/status")


def main(k, in_path, out_path):
    with open(in_path, "rb") as f:
        n = int(np.fromfile(f, dtype=np.uint64, count=1)[0])
        data = np.fromfile(f, dtype=np.float64, count=6 * n)
    if data.size != 6 * n:
        sys.exit("open3d_orient: cannot read " + in_path)
    data = data.reshape(n, 6)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(data[:, :3]))
    cloud.normals = o3d.utility.Vector3dVector(data[:, 3:])

    ctypes.CDLL("libc.so.6").malloc_trim(0)
    with open("/proc/self/clear_refs", "w") as clear:
        clear.write("5")  # reset VmHWM to VmRSS
    base_kb = status_kb("VmRSS")
    start = time.perf_counter()
    cloud.orient_normals_consistent_tangent_plane(k)
    seconds = time.perf_counter() - start
    peak_kb = status_kb("VmHWM")

    # Open3D only flips normals: the sign against the input normal is the whole answer.
    signs = np.where(np.einsum("ij,ij->i", np.asarray(cloud.normals), data[:, 3:]) < 0, -1, 1)
    signs.astype(np.int8).tofile(out_path + ".signs")
    with open(out_path, "w") as out:
        out.write(f"{seconds} {max(0, peak_kb - base_kb)} 0\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: open3d_orient.py K IN OUT")
    main(int(sys.argv[1]), sys.argv[2], sys.argv[3])
