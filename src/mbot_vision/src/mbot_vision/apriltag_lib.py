"""The AprilTag 3 C library (Debian's libapriltag.so.3) called through ctypes.

Why not only python3-apriltag: its `detect` keeps Python's GIL for the whole call (20+ ms at
640x480), so in a node the rospy threads that receive the next image cannot run meanwhile;
ctypes releases the GIL during a foreign call, so receiving and detecting overlap. The
detector here is the same library with the same settings (family, threads, decimate, blur =
quad_sigma, refine_edges, max hamming = bits corrected) and returns the same dictionaries as
python3-apriltag's `detect` (id, hamming, margin, center, 'lb-rb-rt-lt' corners), with the
library's own pixel convention (pixel centres at +0.5); test_apriltag_lib.py checks both give
the same detections. It also avoids the binding's spurious "Unable to create threads" error
(the blur shared between detectors is the C library's and stays: see tags.py).

The structure layouts below are those of apriltag 3.3's apriltag.h, zarray.h, matd.h and
image_types.h.
"""
import ctypes
import ctypes.util

import numpy as np


class _QuadThresh(ctypes.Structure):
    _fields_ = [("min_cluster_pixels", ctypes.c_int), ("max_nmaxima", ctypes.c_int),
                ("critical_rad", ctypes.c_float), ("cos_critical_rad", ctypes.c_float),
                ("max_line_fit_mse", ctypes.c_float), ("min_white_black_diff", ctypes.c_int),
                ("deglitch", ctypes.c_int)]


class _Detector(ctypes.Structure):
    _fields_ = [("nthreads", ctypes.c_int), ("quad_decimate", ctypes.c_float), ("quad_sigma", ctypes.c_float),
                ("refine_edges", ctypes.c_bool), ("decode_sharpening", ctypes.c_double), ("debug", ctypes.c_bool),
                ("qtp", _QuadThresh)]  # the rest of the struct is not touched from Python


class _ImageU8(ctypes.Structure):
    _fields_ = [("width", ctypes.c_int32), ("height", ctypes.c_int32), ("stride", ctypes.c_int32),
                ("buf", ctypes.POINTER(ctypes.c_uint8))]


class _ZArray(ctypes.Structure):
    _fields_ = [("el_sz", ctypes.c_size_t), ("size", ctypes.c_int), ("alloc", ctypes.c_int),
                ("data", ctypes.c_void_p)]


class _Matd(ctypes.Structure):
    _fields_ = [("nrows", ctypes.c_uint), ("ncols", ctypes.c_uint), ("data", ctypes.c_double * 9)]


class _Detection(ctypes.Structure):
    _fields_ = [("family", ctypes.c_void_p), ("id", ctypes.c_int), ("hamming", ctypes.c_int),
                ("decision_margin", ctypes.c_float), ("H", ctypes.POINTER(_Matd)), ("c", ctypes.c_double * 2),
                ("p", (ctypes.c_double * 2) * 4)]


_lib = None


def library():
    """The loaded libapriltag (OSError when it is not installed)."""
    global _lib
    if _lib is None:
        name = ctypes.util.find_library("apriltag") or "libapriltag.so.3"
        lib = ctypes.CDLL(name)
        lib.apriltag_detector_create.restype = ctypes.POINTER(_Detector)
        lib.apriltag_detector_destroy.argtypes = [ctypes.POINTER(_Detector)]
        lib.apriltag_detector_add_family_bits.argtypes = [ctypes.POINTER(_Detector), ctypes.c_void_p, ctypes.c_int]
        lib.apriltag_detector_detect.restype = ctypes.POINTER(_ZArray)
        lib.apriltag_detector_detect.argtypes = [ctypes.POINTER(_Detector), ctypes.POINTER(_ImageU8)]
        lib.apriltag_detections_destroy.argtypes = [ctypes.POINTER(_ZArray)]
        _lib = lib
    return _lib


class CApriltagDetector:
    """One family's detector; `detect(gray)` as python3-apriltag's (see the module doc)."""

    def __init__(self, family, threads=1, maxhamming=1, decimate=1.0, blur=0.0, refine_edges=True):
        lib = library()
        create = getattr(lib, family + "_create", None)
        if create is None:
            raise ValueError("unknown tag family %r" % family)
        create.restype = ctypes.c_void_p
        self._destroy_family = getattr(lib, family + "_destroy")
        self._destroy_family.argtypes = [ctypes.c_void_p]
        self._lib = lib
        self._family = create()
        self._td = lib.apriltag_detector_create()
        if not self._family or not self._td:
            raise MemoryError("apriltag: cannot create the detector")
        td = self._td.contents
        td.nthreads = int(threads)
        td.quad_decimate = float(decimate)
        td.quad_sigma = float(blur)
        td.refine_edges = bool(refine_edges)
        lib.apriltag_detector_add_family_bits(self._td, self._family, int(maxhamming))

    def detect(self, gray):
        img = np.ascontiguousarray(gray, dtype=np.uint8)
        if img.ndim != 2:
            raise ValueError("expected a HxW uint8 image")
        im = _ImageU8(img.shape[1], img.shape[0], img.strides[0], img.ctypes.data_as(ctypes.POINTER(ctypes.c_uint8)))
        za = self._lib.apriltag_detector_detect(self._td, ctypes.byref(im))  # the GIL is released here
        out = []
        try:
            n = za.contents.size
            ptrs = ctypes.cast(za.contents.data, ctypes.POINTER(ctypes.POINTER(_Detection)))
            for k in range(n):
                d = ptrs[k].contents
                out.append({"id": d.id, "hamming": d.hamming, "margin": float(d.decision_margin),
                            "center": np.array([d.c[0], d.c[1]]),
                            "lb-rb-rt-lt": np.array([[d.p[i][0], d.p[i][1]] for i in range(4)])})
        finally:
            self._lib.apriltag_detections_destroy(za)
        return tuple(out)

    def __del__(self):
        try:
            if getattr(self, "_td", None):
                self._lib.apriltag_detector_destroy(self._td)
                self._td = None
            if getattr(self, "_family", None):
                self._destroy_family(self._family)
                self._family = None
        except Exception:  # noqa: BLE001 (interpreter shutdown)
            pass
