"""Opens Talus output in ParaView the ways a user would, and reports what each reader sees.

Run by pvbatch (tests/verification/paraview_client_check.py does): for each line of the JSON
list in argv[1], {"cwd": folder, "path": file as typed there, "reader": "auto" | a reader's
name}, it opens the file from that folder and prints one JSON line: the reader, the time steps,
the number of points at the last step and the point arrays, or the error.
"""
import json
import os
import sys

from paraview import servermanager, simple


def open_with(path, reader):
    if reader == "auto":
        return simple.OpenDataFile(path)
    if reader == "XDMFReader":
        return simple.XDMFReader(FileNames=[path])
    if reader in ("Xdmf3ReaderS", "Xdmf3ReaderT"):
        return getattr(simple, reader)(FileName=[path])
    return getattr(simple, reader)(FileName=path)


def points(data):
    if hasattr(data, "NewIterator") and not hasattr(data, "GetPoints"):
        total, it = 0, data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            total += it.GetCurrentDataObject().GetNumberOfPoints()
            it.GoToNextItem()
        return total
    return data.GetNumberOfPoints()


def main():
    for job in json.loads(sys.argv[1]):
        os.chdir(job["cwd"])
        out = dict(job)
        try:
            r = open_with(job["path"], job["reader"])
            if r is None:
                raise RuntimeError("no reader for " + job["path"])
            times = list(r.TimestepValues or [])
            r.UpdatePipeline(times[-1] if times else 0.0)
            out.update(reader_used=r.GetXMLName(), times=times,
                       points=points(servermanager.Fetch(r)), arrays=sorted(r.PointData.keys()))
            simple.Delete(r)
        except Exception as e:  # reported, not raised: the caller decides what must work
            out["error"] = f"{type(e).__name__}: {e}"
        print("OPEN " + json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
