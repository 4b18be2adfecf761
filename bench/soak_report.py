"""The soak benchmarks' report: resident memory after each render, plotted,
and a one-row table of its early and late levels. Needs only matplotlib, so
Blender's Python (bench/blender_soak.py) can use it as well as bench/soak.py."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESULTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bench", "results")


def write(name, rss, title, ylabel, heading, description):
    """Writes bench/results/<name>.png and <name>.md; returns the table's text."""
    plt.figure(figsize=(5, 3.2))
    plt.plot(range(len(rss)), rss)
    plt.xlabel("render")
    plt.ylabel(ylabel)
    plt.title(title, fontsize=9)
    plt.ylim(bottom=0)
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(RESULTS, name + ".png"), dpi=110)
    plt.close()
    tenth = max(1, len(rss) // 10)
    early, late = sum(rss[tenth:2 * tenth]) / tenth, sum(rss[-tenth:]) / tenth
    text = "\n".join([
        "# " + heading, "", description, "",
        "| renders | mean RSS, renders %d-%d | mean RSS, last %d | growth | max |" % (tenth, 2 * tenth - 1, tenth),
        "|---|---|---|---|---|",
        "| %d | %.1f MiB | %.1f MiB | %+.1f MiB | %.1f MiB |" % (len(rss), early, late, late - early, max(rss))]) + "\n"
    with open(os.path.join(RESULTS, name + ".md"), "w") as f:
        f.write(text)
    return text
