"""Conformance of `./tiger info` against the field's own readers (issue 17).

Runs every test data file that the installed nibabel, pydicom and pynrrd ship through Tiger's `info` command and
through the package's reader, compares dims, spacing, min, max, mean and (where both give one) the affine, and
classifies each file: read-correct, read-WRONG (which fields), refused (Tiger's message), crash (a stack trace,
an unexpected exception, a timeout, or a non-zero exit without a one-line message). Run by conformance.sh, which
makes the virtual environment; this script only needs the Tiger command line as its arguments.

    python conformance.py --out DIR -- java ... tiger.cli.Main
"""

import argparse
import collections
import csv
import datetime
import gzip
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

TIMEOUT_S = 60
LOSSY_JPEG = ("1.2.840.10008.1.2.4.50", "1.2.840.10008.1.2.4.51")
# Companions read through their header file, and files that are code or notes rather than data.
SKIP_SUFFIXES = {".py", ".pyc", ".pyi", ".txt", ".json", ".md", ".rst", ".m", ".dump", ".icc", ".typed", ".ini"}
COMPANION_SUFFIXES = {".img": ".hdr", ".rec": ".par", ".brik": ".head"}


def data_files():
    """(package, path) for every shipped test data file."""
    import nibabel
    import pydicom

    roots = []
    nib_dir = Path(nibabel.__file__).parent
    roots += [("nibabel", d) for d in sorted(nib_dir.rglob("data")) if d.is_dir() and "tests" in d.parts]
    pyd_dir = Path(pydicom.__file__).parent / "data"
    roots += [("pydicom", pyd_dir / "test_files"), ("pydicom", pyd_dir / "charset_files")]
    try:
        import nrrd

        nrrd_dir = Path(nrrd.__file__).parent
        roots += [("pynrrd", d) for d in sorted(nrrd_dir.rglob("data")) if d.is_dir()]
    except ImportError:
        pass
    found = []
    for package, root in roots:
        for f in sorted(root.rglob("*")):
            if not f.is_file() or "__pycache__" in f.parts or f.name.startswith("."):
                continue
            suffix = f.suffix.lower()
            if suffix in SKIP_SUFFIXES or f.name.upper() == "README":
                continue
            stem, _, rest = f.name.partition(".")
            header = COMPANION_SUFFIXES.get("." + rest.lower().removesuffix(".gz"))
            if header and any(f.with_name(stem + s).exists() for s in (header, header.upper())):
                continue
            found.append((package, f))
    return found


def is_dicom(path):
    if path.suffix.lower() in {".dcm", ".dicom"} or "pydicom" in path.parts:
        return True
    with open_maybe_gzip(path) as fh:
        head = fh.read(132)
    return head[128:132] == b"DICM"


def open_maybe_gzip(path):
    return gzip.open(path, "rb") if path.suffix.lower() == ".gz" else open(path, "rb")


# ---- the reference readers: each returns a dict with grid (bool), reason, and the fields when grid ----


def stats(data):
    # NaN as 0: Tiger refuses NaN voxels unless told --replace-nan, which the harness then gives as 0
    data = np.nan_to_num(np.asarray(data, dtype=np.float64), nan=0.0)
    return dict(min=float(np.min(data)), max=float(np.max(data)), mean=float(np.mean(data)))


def ref_nibabel(path):
    import nibabel as nib

    img = nib.load(str(path))
    if not hasattr(img, "dataobj") or not hasattr(img, "shape"):
        return dict(grid=False, reason=f"not an image ({type(img).__name__})")
    shape = img.shape
    dtype = img.get_data_dtype()
    if dtype.fields is not None or np.issubdtype(dtype, np.complexfloating):
        return dict(grid=False, reason=f"not scalar ({dtype})")
    if len(shape) > 4 or (len(shape) == 4 and shape[3] < 1) or any(s == 0 for s in shape):
        return dict(grid=False, reason=f"shape {shape}")
    data = np.asanyarray(img.dataobj)
    minc = isinstance(img, nib.minc1.Minc1Image)  # arrays slowest axis first, time before space
    if len(shape) == 4:
        data = data[0] if minc else data[..., 0]  # Tiger reads time point 0 (--frame 0)
    if minc:
        data = data.T
    dims = list(data.shape) + [1] * (3 - data.ndim)
    zooms = list(img.header.get_zooms()[::-1] if minc else img.header.get_zooms()[:3])
    zooms = zooms[:3] + [1.0] * (3 - min(3, len(zooms)))
    out = dict(grid=True, reader=type(img).__name__, dims=dims, spacing=[float(z) for z in zooms[:3]], **stats(data))
    hdr = img.header
    if hasattr(hdr, "get_sform") and max(int(hdr["sform_code"]), int(hdr["qform_code"])) > 0:
        out["affine"] = np.asarray(img.affine, dtype=float).tolist()
    if minc:  # its spatial columns in Tiger's order, x fastest
        affine = np.asarray(img.affine, dtype=float)
        affine[:3, :3] = affine[:3, 2::-1]
        out["affine"] = affine.tolist()
    return out


def ref_pydicom(path):
    import pydicom
    from pydicom.pixels import apply_modality_lut

    if path.suffix.lower() == ".gz":
        with gzip.open(path, "rb") as fh:
            ds = pydicom.dcmread(fh, force=True)
    else:
        ds = pydicom.dcmread(str(path), force=True)
    if "PixelData" not in ds and "FloatPixelData" not in ds and "DoubleFloatPixelData" not in ds:
        return dict(grid=False, reason="no pixel data")
    samples = int(ds.get("SamplesPerPixel", 1))
    photometric = str(ds.get("PhotometricInterpretation", ""))
    if samples != 1:
        return dict(grid=False, reason=f"colour ({photometric}, {samples} samples)")
    if photometric == "PALETTE COLOR":
        return dict(grid=False, reason="PALETTE COLOR")
    try:
        arr = ds.pixel_array
    except Exception as e:  # a syntax pydicom cannot decode with the installed plugins, or a broken file
        return dict(grid=False, reason=f"pydicom cannot read pixels: {one_line(e)}")
    frames = int(ds.get("NumberOfFrames", 1) or 1)
    if frames == 1 and arr.ndim == 2:
        arr = arr[np.newaxis]
    if arr.ndim != 3:
        return dict(grid=False, reason=f"pixel array shape {arr.shape}")
    try:
        values = apply_modality_lut(arr, ds)
    except Exception as e:
        return dict(grid=False, reason=f"modality LUT fails: {one_line(e)}")
    if "DoseGridScaling" in ds:  # RT Dose: the stored values times the scaling are the dose in Gy
        values = values * float(ds.DoseGridScaling)
    out = dict(grid=True, reader="pydicom", dims=[arr.shape[2], arr.shape[1], arr.shape[0]], **stats(values))
    if str(getattr(ds, "file_meta", {}).get("TransferSyntaxUID", "")) in LOSSY_JPEG:
        # lossy JPEG decoders may differ by one level (T.81 leaves the IDCT's rounding open): pydicom's
        # pylibjpeg-libjpeg and libjpeg's islow, which Tiger's decoder follows, do on JPGExtended.dcm
        out["lossy_tolerance"] = abs(float(ds.get("RescaleSlope", 1) or 1))
    spacing = ds.get("PixelSpacing")
    if spacing is None and "SharedFunctionalGroupsSequence" in ds:
        pm = ds.SharedFunctionalGroupsSequence[0].get("PixelMeasuresSequence")
        spacing = pm[0].get("PixelSpacing") if pm else None
    if spacing is not None and len(spacing) == 2:
        # the slice spacing of one file is not in the data the same way: only x and y are compared
        out["spacing_xy"] = [float(spacing[1]), float(spacing[0])]
        iop, ipp = ds.get("ImageOrientationPatient"), ds.get("ImagePositionPatient")
        if frames == 1 and iop is not None and ipp is not None and len(iop) == 6 and len(ipp) == 3:
            # i along the row direction by the column spacing, j along the column direction; LPS to RAS
            lps_to_ras = np.array([-1.0, -1.0, 1.0])
            out["affine_ij_origin"] = [
                (np.array(iop[:3], dtype=float) * float(spacing[1]) * lps_to_ras).tolist(),
                (np.array(iop[3:], dtype=float) * float(spacing[0]) * lps_to_ras).tolist(),
                (np.array(ipp, dtype=float) * lps_to_ras).tolist(),
            ]
    return out


def ref_pynrrd(path):
    import nrrd

    data, header = nrrd.read(str(path))
    if data.ndim > 3:
        return dict(grid=False, reason=f"shape {data.shape}")
    dims = list(data.shape) + [1] * (3 - data.ndim)
    out = dict(grid=True, reader="pynrrd", dims=dims, **stats(data))
    if "spacings" in header:
        out["spacing"] = [float(s) for s in header["spacings"]] + [1.0] * (3 - data.ndim)
    elif "space directions" in header:
        out["spacing"] = [float(np.linalg.norm(v)) for v in header["space directions"] if v is not None]
    return out


def reference(path):
    name = path.name.lower()
    try:
        if name.endswith((".nrrd", ".nhdr")):
            return ref_pynrrd(path)
        if is_dicom(path):
            return ref_pydicom(path)
        return ref_nibabel(path)
    except Exception as e:
        return dict(grid=False, reason=f"reader fails: {one_line(e)}")


def package_relative(package, path):
    """The file's path from its package's folder, as in nibabel/tests/data/x.nii."""
    parts = path.parts
    i = len(parts) - 1 - parts[::-1].index({"pynrrd": "nrrd"}.get(package, package))
    return "/".join(parts[i:])


def one_line(e):
    return (type(e).__name__ + ": " + str(e)).splitlines()[0][:160]


# ---- Tiger ----


def run_tiger(tiger_cmd, path, options=()):
    """Tiger's info on the file; a DICOM file alone in a folder, since Tiger reads a file's whole series."""
    with tempfile.TemporaryDirectory(prefix="tiger-conf-") as tmp:
        target = path
        if is_dicom(path):
            # Tiger reads no gzip DICOM (given in place, it reads its folder's other files instead): gunzipped
            target = Path(tmp) / path.name.removesuffix(".gz")
            with open_maybe_gzip(path) as src, open(target, "wb") as dst:
                shutil.copyfileobj(src, dst)
        try:
            p = subprocess.run(
                tiger_cmd + ["info", "--volume", str(target), *options], capture_output=True, text=True, timeout=TIMEOUT_S
            )
        except subprocess.TimeoutExpired:
            return dict(status="crash", message=f"timeout after {TIMEOUT_S} s")
        err = p.stderr.strip().replace(str(target), path.name).replace(tmp, "<its folder>")
        if p.returncode == 0:
            try:
                return dict(status="ok", info=json.loads(p.stdout.strip().splitlines()[-1]))
            except (ValueError, IndexError):
                return dict(status="crash", message="exit 0 without JSON: " + p.stdout[:200])
        lines = [l for l in err.splitlines() if l.strip() and not l.startswith("usage:")]
        trace = any(l.lstrip().startswith("at ") or "Exception in thread" in l for l in lines)
        unexpected = lines and re.match(r"tiger info: (java|sun|com)\.[\w.$]+(Exception|Error)", lines[0])
        if trace or unexpected or len(lines) != 1:
            return dict(status="crash", message=" | ".join(lines)[:300] or f"exit {p.returncode}, nothing said")
        return dict(status="refused", message=lines[0].removeprefix("tiger info: "))


# ---- comparison ----


def close(a, b, scale):
    if a is None or b is None:
        return False
    if math.isnan(a) and math.isnan(b):
        return True
    return abs(a - b) <= 1e-5 * max(1.0, scale) + 1e-6 * abs(b)


def compare(info, ref):
    wrong = []
    if list(info["dims"]) != list(ref["dims"]):
        wrong.append(f"dims {info['dims']} vs {ref['dims']}")
    rng = abs(ref["max"] - ref["min"])
    for key in ("min", "max", "mean"):
        if not close(info[key], ref[key], rng) and not abs(info[key] - ref[key]) <= ref.get("lossy_tolerance", -1):
            wrong.append(f"{key} {info[key]:.6g} vs {ref[key]:.6g}")
    if "spacing" in ref:
        if not all(math.isclose(a, b, rel_tol=1e-4, abs_tol=1e-6) for a, b in zip(info["spacing"], ref["spacing"])):
            wrong.append(f"spacing {fmt(info['spacing'])} vs {fmt(ref['spacing'])}")
    if "spacing_xy" in ref:
        if not all(math.isclose(a, b, rel_tol=1e-4) for a, b in zip(info["spacing"][:2], ref["spacing_xy"])):
            wrong.append(f"spacing xy {fmt(info['spacing'][:2])} vs {fmt(ref['spacing_xy'])}")
    if "affine" in info and "affine_ij_origin" in ref:  # one DICOM slice: its k column is not the file's
        m = np.array(info["affine"])
        if not np.allclose(m[:3, [0, 1, 3]].T, np.array(ref["affine_ij_origin"]), atol=1e-3, rtol=1e-5):
            wrong.append(f"affine columns i, j, origin {m[:3, [0, 1, 3]].T.tolist()} vs {ref['affine_ij_origin']}")
    if "affine" in info and "affine" in ref:
        if not np.allclose(np.array(info["affine"]), np.array(ref["affine"]), atol=1e-3, rtol=1e-5):
            wrong.append(f"affine {info['affine']} vs {ref['affine']}")
    return wrong, "affine" in info and ("affine" in ref or "affine_ij_origin" in ref)


def fmt(v):
    return "[" + ", ".join(f"{x:.6g}" for x in v) + "]"


def cause(message):
    """A refusal's message without the file's name and numbers, so that equal causes group together."""
    m = re.sub(r"^\S+?: ", "", message, count=1)
    syntax = re.match(r"transfer syntax [\d.]+ \([^)]*\)", m)
    if syntax:
        return syntax.group(0) + " is compressed with a codec not read here"
    m = re.sub(r"\d+(\.\d+)?", "N", m)
    return m if len(m) <= 110 else m[:110] + "…"


def format_of(path):
    name = path.name.lower().removesuffix(".gz")
    if name.endswith((".nii")):
        return "NIfTI"
    if name.endswith(".hdr"):
        return "NIfTI/Analyze pair"
    if name.endswith((".nrrd", ".nhdr")):
        return "NRRD"
    if is_dicom(path):
        return "DICOM"
    suffix = Path(name).suffix.upper().lstrip(".") or "(none)"
    return {"MNC": "MINC", "PAR": "PAR/REC", "HEAD": "AFNI BRIK", "MGZ": "MGH", "V": "ECAT"}.get(suffix, suffix)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("tiger", nargs="+", help="the command that runs tiger.cli.Main")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    files = data_files()
    for i, (package, path) in enumerate(files):
        ref = reference(path)
        tiger = run_tiger(args.tiger, path)
        retried = tiger["status"] == "refused" and "--replace-nan" in tiger["message"]
        if retried:
            tiger = run_tiger(args.tiger, path, ["--replace-nan", "0"])
        row = dict(
            package=package,
            file=package_relative(package, path),
            format=format_of(path),
            python_grid="yes" if ref.get("grid") else "no",
            python_note=ref.get("reason", ref.get("reader", "")),
            result="",
            detail="",
            affine_compared="",
            warnings="",
        )
        if tiger["status"] == "ok":
            info = tiger["info"]
            row["warnings"] = "; ".join(info.get("warnings", []))
            if not ref.get("grid"):
                row["result"] = "read, no reference"
                row["detail"] = f"dims {info['dims']} min {info['min']:.6g} max {info['max']:.6g}"
            else:
                wrong, compared_affine = compare(info, ref)
                row["affine_compared"] = "yes" if compared_affine else "no"
                row["result"] = "read-WRONG" if wrong else "read-correct"
                row["detail"] = "; ".join(wrong + (["read with --replace-nan 0 after a NaN refusal"] if retried else []))
        else:
            row["result"] = tiger["status"]
            row["detail"] = tiger["message"]
        rows.append(row)
        print(f"[{i + 1}/{len(files)}] {row['result']:<18} {row['file']}  {row['detail'][:100]}", flush=True)
    write(out, rows)


def write(out, rows):
    with open(out / "conformance.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    results = ["read-correct", "read-WRONG", "refused", "crash", "read, no reference"]
    by_format = collections.OrderedDict()
    for r in sorted(rows, key=lambda r: r["format"]):
        by_format.setdefault(r["format"], collections.Counter())[r["result"]] += 1
    from importlib import metadata

    versions = []
    for package in ("nibabel", "pydicom", "pynrrd", "numpy", "pylibjpeg", "pylibjpeg-libjpeg", "pylibjpeg-openjpeg", "pylibjpeg-rle"):
        try:
            versions.append(f"{package} {metadata.version(package)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{package} not installed")
    md = [f"Run {datetime.date.today()} with {', '.join(versions)}; a DICOM file is read alone in a folder "
          "(gunzipped first where shipped as .gz); NaN refusals are retried with --replace-nan 0.", ""]
    md += ["| format | files | read correctly | read wrong | refused (Python reads a 3D grid) | crashes | read, Python has no grid |",
          "|---|---|---|---|---|---|---|"]
    for fmt_name, c in by_format.items():
        grid_refused = sum(1 for r in rows if r["format"] == fmt_name and r["result"] == "refused" and r["python_grid"] == "yes")
        md.append(f"| {fmt_name} | {sum(c.values())} | {c['read-correct']} | {c['read-WRONG']} | "
                  f"{c['refused']} ({grid_refused}) | {c['crash']} | {c['read, no reference']} |")
    total = collections.Counter(r["result"] for r in rows)
    grid_refused = sum(1 for r in rows if r["result"] == "refused" and r["python_grid"] == "yes")
    md.append(f"| **all** | {len(rows)} | {total['read-correct']} | {total['read-WRONG']} | {total['refused']} ({grid_refused}) "
              f"| {total['crash']} | {total['read, no reference']} |")
    md += ["", "Refusals by cause (files; of which the Python reader reads a scalar 3D grid):", "",
           "| cause (Tiger's message, numbers as N) | files | Python reads a grid | examples |", "|---|---|---|---|"]
    causes = collections.OrderedDict()
    for r in rows:
        if r["result"] == "refused":
            causes.setdefault(cause(r["detail"]), []).append(r)
    for c, rs in sorted(causes.items(), key=lambda kv: -len(kv[1])):
        ex = ", ".join(Path(r["file"]).name for r in rs[:3]) + (" ..." if len(rs) > 3 else "")
        md.append(f"| {c.replace('|', '/')} | {len(rs)} | {sum(r['python_grid'] == 'yes' for r in rs)} | {ex} |")
    for title, key in (("Wrong reads", "read-WRONG"), ("Crashes", "crash")):
        md += ["", f"{title}:", ""]
        listed = [r for r in rows if r["result"] == key]
        md += [f"- `{r['file']}`: {r['detail'].replace('|', '/')}" for r in listed] or ["- none"]
    (out / "conformance.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    sys.exit(main())
