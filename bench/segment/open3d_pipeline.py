#!/usr/bin/python3
"""The segmentation an Open3D user writes: RANSAC plane (Open3D's segment_plane), the plane's
inliers removed, DBSCAN clusters (cluster_dbscan) of what is left; the parameters of the PCL
tutorial pipeline that bench/segment/segment_bench.cpp runs (2 cm plane band, 100 iterations,
2 cm neighbourhood, clusters of 100 points or more). DBSCAN with min_points 10 is how Open3D's
documentation clusters; Euclidean clustering is DBSCAN whose every point is a core point.

Usage: open3d_pipeline.py OUT_DIR FRAME.pcd ...
Writes OUT_DIR/<frame stem>/labels.pcd (the labels.pcd layout of ccvfh-segment: one U4 label per
pixel, 0 = no object) so that ccvfh-eval segmentation scores it like ours, and prints one line
per frame with the segmentation time (decoding excluded) and, last, the median.
Needs Debian's python3-open3d (0.16) for /usr/bin/python3.
"""
import os
import statistics
import sys
import time

import numpy as np
import open3d as o3d


def write_labels(path, labels, width, height):
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS label\nSIZE 4\nTYPE U\n"
              f"COUNT 1\nWIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\n"
              f"POINTS {width * height}\nDATA binary\n")
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(labels.astype("<u4").tobytes())
    os.replace(tmp, path)


def pcd_size(path):
    """WIDTH and HEIGHT from the PCD header (Open3D's legacy reader keeps no organisation)."""
    width = height = None
    with open(path, "rb") as f:
        for raw in f:
            words = raw.decode("ascii", "replace").split()
            if words and words[0] == "WIDTH":
                width = int(words[1])
            elif words and words[0] == "HEIGHT":
                height = int(words[1])
            elif words and words[0] == "DATA":
                break
    return width, height


def segment(points):
    """Labels (0 = none, 1.. = cluster) for the finite points."""
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    _, inliers = cloud.segment_plane(distance_threshold=0.02, ransac_n=3, num_iterations=100)
    keep = np.ones(len(points), dtype=bool)
    keep[np.asarray(inliers, dtype=np.int64)] = False
    rest = cloud.select_by_index(np.flatnonzero(keep).tolist())
    clusters = np.asarray(rest.cluster_dbscan(eps=0.02, min_points=10))
    labels = np.zeros(len(points), dtype=np.uint32)
    rest_index = np.flatnonzero(keep)
    next_id = 1
    if clusters.size:
        ids, counts = np.unique(clusters[clusters >= 0], return_counts=True)
        for cid in ids[np.argsort(-counts, kind="stable")]:
            members = clusters == cid
            if members.sum() < 100:
                break
            labels[rest_index[members]] = next_id
            next_id += 1
    return labels


def main():
    if len(sys.argv) < 3:
        print("usage: open3d_pipeline.py OUT_DIR FRAME.pcd ...", file=sys.stderr)
        return 2
    out_dir, frames = sys.argv[1], sys.argv[2:]
    o3d.utility.random.seed(1)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    times = []
    for frame in frames:
        width, height = pcd_size(frame)
        cloud = o3d.io.read_point_cloud(frame, remove_nan_points=False, remove_infinite_points=False)
        xyz = np.asarray(cloud.points)
        if width is None or height is None or width * height != len(xyz):
            print(f"open3d_pipeline: {frame}: not an organised PCD ({len(xyz)} points)", file=sys.stderr)
            return 2
        finite = np.flatnonzero(np.isfinite(xyz).all(axis=1))
        start = time.perf_counter()
        labels_finite = segment(xyz[finite])
        ms = (time.perf_counter() - start) * 1000
        labels = np.zeros(len(xyz), dtype=np.uint32)
        labels[finite] = labels_finite
        stem = os.path.splitext(os.path.basename(frame))[0]
        os.makedirs(os.path.join(out_dir, stem), exist_ok=True)
        write_labels(os.path.join(out_dir, stem, "labels.pcd"), labels, width, height)
        times.append(ms)
        print(f"{stem} {ms:.1f} ms {int(labels.max())} objects")
    print(f"median per frame: Open3D segment_plane + cluster_dbscan {statistics.median(times):.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
