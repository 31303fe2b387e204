#!/usr/bin/env python3
"""Compare mobiface's forced alignment with aeneas and PocketSphinx's aligner on the same
recordings and ground truth. Run on demand, not in CI.

Steps (from the repository root):

  1. Write the test recordings with their exact ground truth and our alignment:
       mvn -B -o test -Dtest=TranscriptAlignerAccuracyTest -Dmobiface.alignCorpus=/tmp/align-corpus
  2. Install the other aligners (PyPI), e.g. in a virtual environment:
       python3 -m venv /tmp/alignvenv && /tmp/alignvenv/bin/pip install aeneas-ng pocketsphinx
     aeneas speaks with espeak (Debian espeak-ng provides the espeak it calls, or tts=espeak-ng);
     pocketsphinx 5 bundles its US English model.
  3. Run:  /tmp/alignvenv/bin/python tools/compare-aligners.py /tmp/align-corpus

Prints one Markdown table row per recording and aligner: word-boundary error median and 95th
percentile in ms (word starts, and ends where the truth has them), and alignment time.
An aligner that cannot be imported or fails on a file is reported as such, not skipped silently.
"""
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
import wave


def words_of(text):
    return [w for w in re.findall(r"[A-Za-z']+", text)]


def errors(truth, got):
    if len(got) != len(truth):
        return None
    e = []
    for (ts, te), (gs, ge) in zip(truth, got):
        e.append(abs(gs - ts))
        if te is not None and ge is not None:
            e.append(abs(ge - te))
    return e


def quantile(values, q):
    v = sorted(values)
    p = q * (len(v) - 1)
    i = int(p)
    j = min(len(v) - 1, i + 1)
    return v[i] + (v[j] - v[i]) * (p - i)


def resampled_16k(path):
    out = tempfile.NamedTemporaryFile(suffix=".wav", delete=False).name
    subprocess.run(["ffmpeg", "-nostdin", "-v", "error", "-y", "-i", path, "-ac", "1",
                    "-ar", "16000", "-acodec", "pcm_s16le", out], check=True)
    return out


def pocketsphinx_align(wav_path, text):
    from pocketsphinx import Decoder
    path16 = resampled_16k(wav_path)
    with wave.open(path16, "rb") as w:
        pcm = w.readframes(w.getnframes())
    os.unlink(path16)
    decoder = Decoder(samprate=16000, bestpath=False, loglevel="FATAL")
    decoder.set_align_text(" ".join(w.lower() for w in words_of(text)))
    decoder.start_utt()
    decoder.process_raw(pcm, full_utt=True)
    decoder.end_utt()
    got = []
    for seg in decoder.seg():
        word = re.sub(r"\(\d+\)$", "", seg.word)
        if word.startswith("<") or word.startswith("["):
            continue
        got.append((seg.start_frame / 100.0, (seg.end_frame + 1) / 100.0))
    return got


def aeneas_align(wav_path, text):
    from aeneas.executetask import ExecuteTask
    from aeneas.task import Task
    words = words_of(text)
    with tempfile.TemporaryDirectory() as d:
        txt = os.path.join(d, "words.txt")
        with open(txt, "w") as f:
            f.write("\n".join(words) + "\n")  # one fragment per word: word-level alignment
        task = Task(config_string="task_language=eng|is_text_type=plain|os_task_file_format=json")
        task.audio_file_path_absolute = os.path.abspath(wav_path)
        task.text_file_path_absolute = txt
        ExecuteTask(task).execute()
        got = [(float(f.begin), float(f.end)) for f in task.sync_map_leaves()
               if f.text_fragment.text.strip()]
    return got


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    corpus = sys.argv[1]
    names = sorted(f[:-5] for f in os.listdir(corpus) if f.endswith(".json"))
    if not names:
        sys.exit(f"{corpus}: no recordings (run step 1 of this script's docstring)")
    print("| recording | aligner | word median ms | word p95 ms | seconds |")
    print("|---|---|---|---|---|")
    for name in names:
        with open(os.path.join(corpus, name + ".json")) as f:
            data = json.load(f)
        with open(os.path.join(corpus, name + ".txt")) as f:
            text = f.read()
        wav_path = os.path.join(corpus, name + ".wav")
        truth = [(s, e) for s, e in data["truth"]]
        rows = [("mobiface (synthesise and align)",
                 lambda: [(s, e) for s, e in data["mobiface"]], data["mobifaceSeconds"])]
        rows.append(("aeneas-ng", lambda: aeneas_align(wav_path, text), None))
        rows.append(("pocketsphinx 5 (set_align_text)",
                     lambda: pocketsphinx_align(wav_path, text), None))
        for label, run, seconds in rows:
            t0 = time.perf_counter()
            try:
                got = run()
            except Exception as ex:  # reported, not hidden
                print(f"| {name} | {label} | failed: {type(ex).__name__}: {ex} | | |")
                continue
            took = seconds if seconds is not None else time.perf_counter() - t0
            e = errors(truth, got)
            if e is None:
                print(f"| {name} | {label} | {len(got)} words for {len(truth)} | | {took:.2f} |")
                continue
            print(f"| {name} | {label} | {1000 * statistics.median(e):.0f} | "
                  f"{1000 * quantile(e, 0.95):.0f} | {took:.2f} |")


if __name__ == "__main__":
    main()
