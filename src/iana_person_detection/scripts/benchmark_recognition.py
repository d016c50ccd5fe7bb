#!/usr/bin/env python3
"""Benchmark: LFW View 1 DevTest verification, open-set identification over tracks, update rule.

Reads the embedding cache written by lfw_embeddings.py. Only images in which HOG found the centred
face are used for identification (the robot never embeds a face it did not detect); verification
uses every pair, with the median box for the 12 undetected images, as in perception-anchors.md.

The verification threshold is chosen on pairs built from gallery.txt images that occur in no
DevTest pair, so the DevTest pairs play no part in choosing it.

  nice -n 10 python3 scripts/benchmark_recognition.py --lfw /work/shared/datasets/faces/lfw --cache /tmp/lfw.npz
"""

import argparse
import itertools
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_matching import (DecisionRule, Gallery, KnownPerson, accepts_update,  # noqa: E402
                                                 confidence_from_distance, decide_track)


def image_path(name, number):
    return "%s/%s_%04d.jpg" % (name, name, int(number))


def read_pairs(path):
    lines = [l.split() for l in open(path).read().splitlines()[1:] if l.strip()]
    return [((l[0], l[1]), (l[0], l[2]), True) if len(l) == 3 else ((l[0], l[1]), (l[2], l[3]), False)
            for l in lines]


def rates(distances, same, threshold):
    accept = distances <= threshold
    tpr = np.mean(accept[same])
    fpr = np.mean(accept[~same])
    return np.mean(accept == same), tpr, fpr


def best_threshold(distances, same):
    candidates = np.unique(np.round(distances, 3))
    accuracies = [rates(distances, same, t)[0] for t in candidates]
    return float(candidates[int(np.argmax(accuracies))]), float(np.max(accuracies))


def verification(args, index, emb):
    pairs = read_pairs(os.path.join(args.lfw, "pairsDevTest.txt"))
    pair_images = {image_path(*a) for a, b, _ in pairs} | {image_path(*b) for a, b, _ in pairs}
    gallery = [l.split("\t") for l in open(os.path.join(args.lfw, "gallery.txt")).read().splitlines()
               if l and not l.startswith("#")]
    by_person = {}
    for person, rel in gallery:
        rel = rel.replace("images/", "")
        if rel not in pair_images:
            by_person.setdefault(person, []).append(rel)
    same_pairs = [(a, b) for imgs in by_person.values() for a, b in itertools.combinations(imgs, 2)]
    rng = np.random.default_rng(1)
    people = sorted(by_person)
    diff_pairs = []
    while len(diff_pairs) < len(same_pairs):
        p, q = rng.choice(len(people), 2, replace=False)
        diff_pairs.append((rng.choice(by_person[people[p]]), rng.choice(by_person[people[q]])))
    sel_d = np.array([np.linalg.norm(emb[index[a]] - emb[index[b]]) for a, b in same_pairs + diff_pairs])
    sel_same = np.array([True] * len(same_pairs) + [False] * len(diff_pairs))
    threshold, sel_acc = best_threshold(sel_d, sel_same)
    print("## Verification (LFW View 1 DevTest, 500 same + 500 different pairs)")
    print("threshold chosen on %d same + %d different pairs of %d gallery images outside DevTest pairs: "
          "%.3f (accuracy there %.1f %%)" % (len(same_pairs), len(diff_pairs),
                                             sum(map(len, by_person.values())), threshold, 100 * sel_acc))
    d = np.array([np.linalg.norm(emb[index[image_path(*a)]] - emb[index[image_path(*b)]]) for a, b, _ in pairs])
    same = np.array([s for _, _, s in pairs])
    for label, t in (("chosen", threshold), ("dlib's documented 0.6", 0.6), ("0.5", 0.5)):
        acc, tpr, fpr = rates(d, same, t)
        print("DevTest at %s (%.3f): accuracy %.1f %%, TPR %.1f %%, FPR %.1f %%" % (label, t, 100 * acc, 100 * tpr, 100 * fpr))
    oracle_t, oracle_acc = best_threshold(d, same)
    print("(for reference only, the best threshold on DevTest itself: %.3f -> %.1f %%)" % (oracle_t, 100 * oracle_acc))
    return threshold


def open_set(args, index, emb, found):
    gallery = [l.split("\t") for l in open(os.path.join(args.lfw, "gallery.txt")).read().splitlines()
               if l and not l.startswith("#")]
    by_person = {}
    dropped = 0
    for person, rel in gallery:
        i = index[rel.replace("images/", "")]
        if found[i]:
            by_person.setdefault(person, []).append(i)
        else:
            dropped += 1
    people = sorted(by_person)
    n_unknown = len(people) // 3
    rng = np.random.default_rng(args.seed)
    thresholds = (0.45, 0.5, 0.55, 0.6)
    counts = {("track", t): np.zeros(4) for t in thresholds}
    counts.update({("frame", t): np.zeros(4) for t in thresholds})
    counts.update({("meandist", t): np.zeros(4) for t in thresholds})
    genuine_update, impostor_update = {}, {}
    two_frame = {True: [], False: []}   # known track?: 2-frame mean distances
    # The tracker's rule frame by frame (decide_track, early decisions included): outcome and frame count.
    rules = {"default: always decided at 2 (0.5)": DecisionRule(min_frames=2),
             "session-3 default: known at 2 <= 0.45, unknown at 2 >= 0.55, always decided at 3":
                 DecisionRule(min_frames=3, early_known_distance=0.45, early_unknown_distance=0.55),
             "always decided at 2 (0.48)": DecisionRule(threshold=0.48, min_frames=2),
             "always decided at 2 (0.52)": DecisionRule(threshold=0.52, min_frames=2),
             "none early": DecisionRule(min_frames=3, early_known_frames=0, early_unknown_frames=0),
             "known at 2 <= 0.45, decided at 3": DecisionRule(min_frames=3, early_known_distance=0.45),
             "unknown at 2 >= 0.60, decided at 3": DecisionRule(min_frames=3, early_unknown_frames=2, early_unknown_distance=0.60),
             "unknown at 2 >= 0.58, decided at 3": DecisionRule(min_frames=3, early_unknown_frames=2, early_unknown_distance=0.58),
             "unknown at 2 >= 0.55, decided at 3": DecisionRule(min_frames=3, early_unknown_frames=2, early_unknown_distance=0.55),
             "known at 2 <= 0.40, always decided at 3": DecisionRule(min_frames=3, early_known_distance=0.40),
             "known at 2 <= 0.45, always decided at 5": DecisionRule(min_frames=5, early_known_distance=0.45),
             "session-2 default (known at 2 <= 0.40, decided at 5)": DecisionRule(min_frames=5, early_known_distance=0.40)}
    sequential = {name: {"known": np.zeros(3), "unknown": 0, "frames_known": [], "frames_unknown": []}
                  for name in rules}
    for split in range(args.splits):
        order = rng.permutation(len(people))
        unknown = [people[i] for i in order[:n_unknown]]
        known = [people[i] for i in order[n_unknown:]]
        enrol, probes = {}, {}
        for k, person in enumerate(known):
            imgs = rng.permutation(by_person[person])
            enrol[person], probes[person] = imgs[:args.enrol], imgs[args.enrol:]
        g = Gallery([KnownPerson(k, p, emb[enrol[p]]) for k, p in enumerate(known)])
        name_of = {k: p for k, p in enumerate(known)}
        tracks = []   # (true name or None, list of image indices)
        for person in known:
            tracks += [(person, list(rng.choice(probes[person], args.track_frames, replace=False)))
                       for _ in range(args.tracks_per_person)]
        for person in unknown:
            tracks += [(None, list(rng.choice(by_person[person], args.track_frames, replace=False)))
                       for _ in range(args.tracks_per_person)]
        for truth, imgs in tracks:
            # The margin an early decision at 2 frames has: the 2-frame mean distance to the nearest person.
            two_frame[truth is not None].append(decide_track(g, emb[imgs[:2]], DecisionRule())[2])
            for name, rule in rules.items():
                for n in range(1, len(imgs) + 1):
                    state, person, _ = decide_track(g, emb[imgs[:n]], rule)
                    if state is not None:
                        break
                named = name_of[person.id] if state == "known" else None
                r = sequential[name]
                if truth is not None:
                    r["known"][0 if named == truth else (1 if named else 2)] += 1
                    r["frames_known"].append(n)
                else:
                    r["unknown"] += named is not None
                    r["frames_unknown"].append(n)
            for kind, vectors in (("track", [emb[imgs].mean(axis=0)]), ("frame", list(emb[imgs])),
                                  ("meandist", [emb[imgs]])):
                for v in vectors:
                    m = g.match_track(v) if kind == "meandist" else g.match(v)
                    for t in thresholds:
                        named = name_of[m.person.id] if m.distance <= t else None
                        # counts: known-correct, known-wrong-name, known-unknown, unknown-greeted
                        c = counts[(kind, t)]
                        if truth is not None:
                            c[0 if named == truth else (1 if named else 2)] += 1
                        elif named is not None:
                            c[3] += 1
        # Update rule: every probe frame of a known person, asked for its own person (genuine)
        # and for every other enrolled person (what a mis-decided track would learn).
        for person in known + unknown:
            frames = probes.get(person, by_person[person])
            for v in emb[frames]:
                for pid, other in name_of.items():
                    for mc in (0.75, 0.8, 0.85, 0.9):
                        ok = accepts_update(g, pid, v, mc)
                        bucket = genuine_update if other == person else impostor_update
                        bucket.setdefault(mc, []).append(ok)
    n_known_tracks = args.splits * len(known) * args.tracks_per_person
    n_unknown_tracks = args.splits * n_unknown * args.tracks_per_person
    print()
    print("## Open set (gallery.txt: %d identities, %d images without a HOG face dropped)" % (len(people), dropped))
    print("%d splits: %d enrolled (mean of %d images), %d unknown; %d tracks of %d frames per person"
          % (args.splits, len(known), args.enrol, n_unknown, args.tracks_per_person, args.track_frames))
    print("| probe | threshold | known: correct / wrong name / unknown | unknown tracks greeted by a name |")
    print("|---|---|---|---|")
    labels = {"track": "distance of the track's mean embedding (%d frames)" % args.track_frames,
              "meandist": "mean of the %d frame distances (tracker rule)" % args.track_frames,
              "frame": "single frame"}
    for kind in ("meandist", "track", "frame"):
        nk = n_known_tracks * (args.track_frames if kind == "frame" else 1)
        nu = n_unknown_tracks * (args.track_frames if kind == "frame" else 1)
        for t in thresholds:
            c = counts[(kind, t)]
            print("| %s | %.2f | %.1f / %.1f / %.1f %% | %.2f %% |" % (labels[kind], t,
                100 * c[0] / nk, 100 * c[1] / nk, 100 * c[2] / nk, 100 * c[3] / nu))
    print()
    print("## The tracker's rule applied frame by frame (decide_track), frames needed to decide")
    print("| rule | known: correct / wrong name / unknown | unknown tracks named | frames to decide, known tracks: "
          "mean / share decided at 2 / at 3 | unknown tracks: mean / share at 2 / share at 3 |")
    print("|---|---|---|---|---|")
    for name, r in sequential.items():
        fk, fu = np.array(r["frames_known"]), np.array(r["frames_unknown"])
        print("| %s | %.1f / %.1f / %.1f %% | %.2f %% | %.2f / %.1f / %.1f %% | %.2f / %.1f / %.1f %% |" % (
            name, *(100 * r["known"] / n_known_tracks), 100 * r["unknown"] / n_unknown_tracks,
            fk.mean(), 100 * np.mean(fk <= 2), 100 * np.mean(fk <= 3), fu.mean(), 100 * np.mean(fu <= 2), 100 * np.mean(fu <= 3)))
    known2, unknown2 = np.array(two_frame[True]), np.array(two_frame[False])
    print("2-frame mean distance to the nearest person: known tracks max %.3f (99.9th pct %.3f), "
          "unknown tracks min %.3f (0.1th pct %.3f)" % (known2.max(), np.percentile(known2, 99.9),
                                                        unknown2.min(), np.percentile(unknown2, 0.1)))
    print()
    print("## Update rule (frame to person mean, nearest-person check), share of frames accepted")
    print("| min_confidence_update | max distance | genuine frames | frames of another person |")
    print("|---|---|---|---|")
    for mc in sorted(genuine_update):
        print("| %.2f | %.2f | %.1f %% | %.3f %% (%d of %d) |" % (
            mc, 2 * (1 - mc), 100 * np.mean(genuine_update[mc]), 100 * np.mean(impostor_update[mc]),
            int(np.sum(impostor_update[mc])), len(impostor_update[mc])))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--cache", required=True)
    parser.add_argument("--splits", type=int, default=20)
    parser.add_argument("--enrol", type=int, default=5)
    parser.add_argument("--track-frames", type=int, default=5)
    parser.add_argument("--tracks-per-person", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    data = np.load(args.cache)
    index = {p: i for i, p in enumerate(data["paths"])}
    verification(args, index, data["embeddings"])
    open_set(args, index, data["embeddings"], data["found_hog"])


if __name__ == "__main__":
    main()
