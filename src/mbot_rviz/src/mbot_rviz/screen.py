"""What a user sees of rviz under Xvfb: a screenshot of the display and the text on it (OCR).
Used by mbot_rviz's panel_rviz.test and mbot_bringup's rviz_mapping.test. Needs xwd
(x11-apps), convert (imagemagick) and tesseract (tesseract-ocr)."""
import os
import re
import subprocess


def screenshot(display, path):
    """The X display's root window as a PNG at `path` (xwd | convert)."""
    xwd = subprocess.run(["xwd", "-root", "-display", display], capture_output=True, timeout=30, check=True)
    subprocess.run(["convert", "xwd:-", path], input=xwd.stdout, timeout=30, check=True)
    return path


def ocr(path):
    """The screen's text, lower case, whitespace squeezed: tesseract on the upscaled grey image
    (rviz's small font), automatic page segmentation; and on it thresholded and negated, sparse
    text (light text on a dark button: STOP ROBOT). The two readings are joined by " | "."""
    texts = []
    for name, extra, psm in (("ocr", [], "3"), ("ocr_negated", ["-threshold", "50%", "-negate"], "11")):
        big = path[:-4] + "_%s.png" % name
        subprocess.run(["convert", path, "-colorspace", "Gray", "-resize", "200%"] + extra + [big], timeout=30,
                       check=True)
        out = subprocess.run(["tesseract", big, "-", "--psm", psm], capture_output=True, text=True, timeout=60)
        texts.append(out.stdout.lower())
        os.remove(big)
    return re.sub(r"\s+", " ", " | ".join(texts))


def missing(text, expected):
    """The names in `expected` ({name: regex}) whose regex does not occur in `text`."""
    return [name for name, pattern in expected.items() if not re.search(pattern, text)]
