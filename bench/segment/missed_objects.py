#!/usr/bin/python3
"""Why a segmentation misses objects on ccvfh-synth scenes: for every truth object that no segment
matches at IoU >= 0.5 (ccvfh-eval segmentation's rule), whether it was joined with another object
(the segment holding most of its pixels also holds more than a fifth as many pixels of other
objects), split (no segment holds half of it) or left without a segment (half of it or more in no
segment); and, of the joined ones, how many were joined with a neighbour of their own colour (the
same drawn palette or body colour in scene_NNN.json: the clutter groups' one-colour rows).

Usage: missed_objects.py STUDY_OUT METHOD FIRST LAST [--list]
  STUDY_OUT: the OUT of scripts/segment-study.sh (its truth/ links and METHOD/scene_NNN/labels.pcd);
  METHOD: ours, tutorial or open3d; FIRST LAST: the scene numbers of a group (OUT/groups.txt).
  --list: also one line per missed object (its drawn class and size, best IoU, why missed), the
  objects found of each class, and the wrong segments (best IoU < 0.5) by the class of the object
  they overlap most: what a group's misses have in common.
Needs numpy (Debian's python3-numpy).
"""
import glob
import json
import os
import sys

import numpy as np


def labels(path):
    """The label field of a binary one-field PCD (io::saveLabels, labels.pcd)."""
    data = open(path, "rb").read()
    start = data.index(b"DATA binary\n") + len(b"DATA binary\n")
    return np.frombuffer(data[start:], dtype="<u4")


def colour(model):
    return json.dumps(model.get("palette_hsv")), json.dumps(model.get("body_hsv"))


def main():
    if len(sys.argv) not in (5, 6) or (len(sys.argv) == 6 and sys.argv[5] != "--list"):
        print("usage: missed_objects.py STUDY_OUT METHOD FIRST LAST [--list]", file=sys.stderr)
        return 2
    study, method, first, last = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    listing = len(sys.argv) == 6
    per_class = {}  # class -> [found, objects]
    wrong = {}      # class of the object a wrong segment overlaps most ("no object") -> segments
    counts = {"found": 0, "joined": 0, "split": 0, "no segment": 0}
    same = other = 0
    for truth in sorted(glob.glob(os.path.join(study, "truth", "scene_*.pcd"))):
        number = int(os.path.basename(truth)[len("scene_"):-len(".pcd")])
        if not first <= number <= last:
            continue
        t = labels(truth)
        s = labels(os.path.join(study, method, f"scene_{number:03d}", "labels.pcd"))
        scene = json.load(open(os.path.realpath(truth).replace("_labels.pcd", ".json")))
        models = {o["k"]: o.get("model", {}) for o in scene["objects"]}
        drawn = {o["k"]: o for o in scene["objects"]}
        valid = t != 0
        obj = np.where(t >= 20, t // 10, 0)
        if listing:
            for g in np.unique(s[valid & (s > 0)]):
                seg = (s == g) & valid
                objs, oc = np.unique(obj[seg], return_counts=True)
                ious = [np.sum(seg & (obj == o)) / np.sum(seg | ((obj == o) & valid)) for o in objs if o]
                if not ious or max(ious) < 0.5:
                    most = [o for o in objs[np.argsort(-oc)] if o]
                    key = drawn[int(most[0])]["class"] if most else "no object"
                    wrong[key] = wrong.get(key, 0) + 1
        for o in np.unique(obj[obj > 0]):
            mine = (obj == o) & valid
            segs, cnt = np.unique(s[mine], return_counts=True)
            best = max((np.sum((s == g) & mine) / np.sum(((s == g) & valid) | mine)) if g else 0.0 for g in segs)
            kind = drawn[int(o)]["class"]
            per_class.setdefault(kind, [0, 0])[1] += 1

            def missed(why):
                counts[why] += 1
                if listing:
                    size = " x ".join(f"{100 * d:.2f}" for d in drawn[int(o)]["dimensions"])
                    print(f"scene {number} object {o}: {kind} {size} cm, best IoU {best:.2f}, {why}")

            if best >= 0.5:
                counts["found"] += 1
                per_class[kind][0] += 1
                continue
            g = segs[np.argmax(cnt)]
            if cnt.max() < 0.5 * mine.sum():
                missed("split")
                continue
            if g == 0:
                missed("no segment")
                continue
            others, oc = np.unique(obj[(s == g) & valid & (obj != o) & (obj > 0)], return_counts=True)
            if not len(others) or oc.sum() <= 0.2 * mine.sum():
                missed("split")
                continue
            missed("joined")
            if colour(models.get(int(others[np.argmax(oc)]), {})) == colour(models.get(int(o), {})):
                same += 1
            else:
                other += 1
    print(f"{method} scenes {first}-{last}: " + ", ".join(f"{k} {v}" for k, v in counts.items()) +
          f"; joined with a neighbour of its own colour {same}, of another colour {other}")
    if listing:
        print("found by class: " + ", ".join(f"{k} {f} of {n}" for k, (f, n) in sorted(per_class.items())))
        print("wrong segments by the object they overlap most: " +
              (", ".join(f"{k} {n}" for k, n in sorted(wrong.items())) or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
