#!/usr/bin/env python3
"""PocketSphinx sendump (8-bit quantised log mixture weights) -> Sphinx-III mixture_weights,
which SphinxTrain's bw needs. Layout facts from sphinxtrain's python/cmusphinx/sendump.py."""
import struct, sys
import numpy as np

def read_sendump(path):
    with open(path, "rb") as f:
        data = f.read()
    pos = 0
    fmt = "<I"
    def read_int():
        nonlocal pos, fmt
        v = struct.unpack_from(fmt, data, pos)[0]
        if v > 65536 and fmt == "<I":
            fmt = ">I"; v = struct.unpack_from(fmt, data, pos)[0]
        pos += 4
        return v
    def read_str():
        nonlocal pos
        n = read_int()
        if n == 0: return None
        s = data[pos:pos + n - 1].decode("ascii"); pos += n
        return s
    read_str()  # title
    hdr = {}
    while True:
        s = read_str()
        if s is None: break
        parts = s.split()
        if len(parts) == 2 and parts[1].isdigit(): hdr[parts[0]] = int(parts[1])
    shift = hdr.get("mixw_shift", 10)
    n_feat = hdr.get("feature_count", 0)
    if hdr.get("cluster_count", 0) != 0: sys.exit("clustered sendump not handled")
    n_gau = read_int(); n_sen = read_int()
    raw = np.frombuffer(data, dtype=np.uint8, count=n_feat * n_gau * n_sen, offset=pos)
    raw = raw.reshape(n_feat, n_gau, n_sen).astype(np.int64) << shift
    w = np.power(1.0001, -raw.astype(np.float64))          # [feat][gau][sen]
    return np.transpose(w, (2, 0, 1))                       # [sen][feat][gau]

def write_mixw(path, w):
    d1, d2, d3 = w.shape
    with open(path, "wb") as f:
        head = b"s3\nversion 1.0\n"
        lsb = (len(head) + len(b"endhdr\n")) & 3
        f.write(head + b" " * ((4 - lsb) & 3) + b"endhdr\n")
        f.write(struct.pack("=i", 0x11223344))
        f.write(struct.pack("=IIII", d1, d2, d3, d1 * d2 * d3))
        f.write(w.astype("=f4").tobytes())

if __name__ == "__main__":
    w = read_sendump(sys.argv[1])
    print("senones %d, streams %d, gaussians %d; weight sums min %.3f max %.3f" % (w.shape + (w.sum(2).min(), w.sum(2).max())))
    write_mixw(sys.argv[2], w)
