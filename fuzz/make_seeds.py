#!/usr/bin/env python3
"""Writes the seed corpus fuzz/corpus/<target>/ (docs/fuzzing.md): real frames, log lines and
small valid files, each made here (hydro seeds are cut-down copies of the project's databases in
scenarios/data/hydro). Deterministic; run from anywhere: fuzz/make_seeds.py. The MCAP seeds are
not made here: they were written once with liftsim's McapWriter (docs/fuzzing.md) and are kept.
Regression inputs of bugs found by fuzzing (fuzz/corpus/<target>/regression-*) are kept too."""

import os
import random
import struct

ROOT = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(ROOT)
CORPUS = os.path.join(ROOT, "corpus")
HYDRO = os.path.join(REPO, "scenarios", "data", "hydro")

EFF = 0x80000000
RTR = 0x40000000


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def j1939_id(priority, pgn, sa):
    return ((priority & 7) << 26) | ((pgn & 0x3FFFF) << 8) | sa


def bjm_payload(x, y, buttons=0):
    """A BJM payload for stick (x, y) in [-1, 1] (bjm.h layout), reserved bits set."""
    word = 0

    def axis(v, start):
        nonlocal word
        pos = round(abs(v) * 1000)
        neutral = 1 if pos == 0 else 0
        neg = 1 if pos and v < 0 else 0
        posi = 1 if pos and v > 0 else 0
        word |= neutral << start | neg << (start + 2) | posi << (start + 4) | pos << (start + 6)

    axis(x, 0)
    axis(y, 16)
    word |= 0xF << 32 | 0xF << 36  # reserved, detents not available
    word |= buttons << 40
    return struct.pack("<Q", word)


BJM1 = j1939_id(3, 0xFDD6, 0x33)
BJM2 = j1939_id(3, 0xFDD8, 0x33)
EJM1 = j1939_id(3, 0xFDD7, 0x33)


def frame_bytes(can_id, data, extended=True, remote=False, error=False):
    """The 14-byte frame layout of fuzz/can_frame_checks.h ArbitraryFrame."""
    flags = (1 if extended else 0) | (2 if remote else 0) | (4 if error else 0) | (len(data) << 4)
    return struct.pack("<BI", flags, can_id) + data.ljust(8, b"\0")


def cannelloni(seq, frames):
    out = struct.pack(">BBBH", 2, 0, seq, len(frames))
    for can_id, data in frames:
        out += struct.pack(">IB", can_id, len(data)) + (b"" if can_id & RTR else data)
    return out


def main():
    rng = random.Random(20261212)

    # cannelloni: real datagrams of joystick frames, and the cases the decoder must report.
    stick = bjm_payload(0.5, -0.25)
    write("cannelloni", "bjm1_bjm2", cannelloni(7, [(BJM1 | EFF, stick), (BJM2 | EFF, bjm_payload(0, 1))]))
    write("cannelloni", "empty", cannelloni(0, []))
    write("cannelloni", "standard_and_remote",
          cannelloni(1, [(0x123, b"\x01\x02\x03"), (0x7FF | RTR, b"\0" * 4)]))
    fd = struct.pack(">BBBH", 2, 0, 3, 1) + struct.pack(">IBB", BJM1 | EFF, 0x80 | 12, 0) + bytes(12)
    write("cannelloni", "canfd_rejected", fd)
    write("cannelloni", "truncated", cannelloni(9, [(BJM1 | EFF, stick)])[:-3])
    write("cannelloni", "trailing", cannelloni(9, [(BJM1 | EFF, stick)]) + b"\0")
    many = [(j1939_id(6, 0xFF50 + i % 4, 0x80) | EFF, bytes(rng.randrange(256) for _ in range(8)))
            for i in range(40)]
    write("cannelloni", "feedback_batch", cannelloni(200, many))

    # candump: lines as candump -L writes them, and the forms the parser accepts or refuses.
    write("candump", "joystick.log",
          "(1699999999.123456) vcan0 0CFDD633#107D0100FF400000\n"
          "(1699999999.133456) vcan0 0CFDD833#1100000000FFFF00\n"
          "(1699999999.143456) can0 0CFDD633#11.00.00.00.FF.40.00.00 R\n")
    write("candump", "mixed.log",
          "# hand-written comment\n\n(0000000001.000000) vcan0 123#DEADBEEF\n"
          "(0000000001.000100) vcan0 7FF#R\n(0000000001.000200) vcan0 18FF5080#R8\n"
          "(0000000001.000300) vcan0 20000004#0000000000000000 T\n")
    write("candump", "canfd.log", "(1.000000) vcan0 0CFDD633##1DEADBEEF\n")
    write("candump", "bad_time.log", "(1.12) vcan0 123#00\n")
    write("candump", "long_dlc.log", "(1.000000) vcan0 123#0011223344556677_9\n")

    # bjm / ejm: 14-byte frames (flags, id, data), then bytes for the binding and stick values.
    tail = bytes(rng.randrange(256) for _ in range(48))
    write("bjm", "centre", frame_bytes(BJM1, bjm_payload(0, 0)) + tail)
    write("bjm", "right_forward", frame_bytes(BJM1, bjm_payload(1, 0.3, 0x55)) + tail)
    write("bjm", "left_back", frame_bytes(BJM2, bjm_payload(-0.75, -1)) + tail)
    na = b"\xff" * 8
    write("bjm", "not_available", frame_bytes(BJM1, na) + tail)
    err = struct.pack("<Q", (1022 << 6) | (1022 << 22) | 0xAAAA_FFFF_0000_0000)
    write("bjm", "error_position", frame_bytes(BJM1, err) + tail)
    write("bjm", "short", frame_bytes(BJM1, b"\x10\x7d\x01")[:14] + tail)
    ejm = struct.pack("<Q", (1 | 1 << 4 | 500 << 6) | (1 << 16 | 1 << 18 | 250 << 22) |
                      (1 << 32 | 1 << 36 | 1000 << 38) | 0xFFFF << 48)
    write("ejm", "twist", frame_bytes(EJM1, ejm) + tail)
    write("ejm", "centre", frame_bytes(EJM1, struct.pack("<Q", 1 | 1 << 16 | 1 << 32 | 0xFFFF << 48)) + tail)
    write("ejm", "not_available", frame_bytes(EJM1, na) + tail)
    write("ejm", "remote", frame_bytes(EJM1, b"", remote=True) + tail)

    # can_command_input: configuration bytes then frames; random, several sizes.
    for n, size in enumerate([64, 300, 1500, 4000]):
        write("can_command_input", f"random_{n}", bytes(rng.randrange(256) for _ in range(size)))

    # dbc: a small database with the statements liftsim reads and skips.
    write("dbc", "small.dbc",
          'VERSION "seed"\n\nNS_ :\n\tCM_\n\tBA_DEF_\n\nBS_:\n\nBU_: A B\n\n'
          "BO_ 2566869811 Msg: 8 A\n"
          ' SG_ Le : 0|12@1+ (0.5,-10) [-10|2037.5] "m" B\n'
          ' SG_ Be : 23|16@0- (0.01,0) [-327.68|327.67] "deg" B,A\n'
          ' SG_ Mux M : 56|8@1+ (1,0) [0|255] "" B\n'
          ' SG_ Wide : 0|64@1+ (1,0) [0|0] "" B\n\n'
          "BO_ 291 Std: 2 B\n SG_ Flag : 15|1@0+ (1,0) [0|1] \"\" A\n\n"
          'CM_ SG_ 291 Flag "a comment";\n'
          'BA_DEF_ BO_ "GenMsgCycleTime" INT 0 10000;\n'
          'BA_ "GenMsgCycleTime" BO_ 2566869811 20;\n'
          'VAL_ 2566869811 Le 4094 "Error" 4095 "Not available" ;\n')
    write("dbc", "bad_signal.dbc", 'BO_ 1 M: 1 A\n SG_ S : 4|8@1+ (1,0) [0|1] "" B\n')
    with open(os.path.join(REPO, "io", "dbc", "liftsim.dbc"), "rb") as f:
        write("dbc", "liftsim.dbc", f.read())

    # dbc_bits: start bit, length, order, buffer size and bytes, value.
    for n in range(6):
        write("dbc_bits", f"random_{n}", bytes(rng.randrange(256) for _ in range(8 + 12 * n)))

    # feedback_frames: crane values (doubles), statuses, index, time, source address, priority.
    def feedback(values, statuses=(0, 0, 0, 0, 3), index=0, time_ns=1_000_000_000, sa=0x80, prio=3):
        return (struct.pack("<10d", *values) + bytes(statuses) + bytes([index]) +
                struct.pack("<q", time_ns) + bytes([sa, prio]))
    write("feedback_frames", "typical",
          feedback([-1.5708, 0.01, 1.2217, -0.002, 20.0, 0.1, 12.3, 490332.5, 510000.0, 1.04]))
    nan = float("nan")
    write("feedback_frames", "not_available",
          feedback([nan] * 10, statuses=(3, 3, 3, 3, 3), time_ns=-5))
    write("feedback_frames", "limits",
          feedback([3.14159265, 1e9, -1e9, float("inf"), -1.0, -float("inf"), 1e300, 1e12, -1.0, 70.0],
                   index=255, time_ns=2**62, sa=253, prio=7))

    # scenario_loader: the default scenario, the gantry crane's, a minimal one and broken ones
    # (written here).
    for name in ("osv_lift_in_air.yaml", "shipyard_gantry_lift.yaml"):
        with open(os.path.join(REPO, "scenarios", name), "rb") as f:
            write("scenario_loader", name, f.read())
    write("scenario_loader", "not_a_map.yaml", "- liftsim_scenario: 1\n- [1, 2\n")
    write("scenario_loader", "wrong_version.yaml", "liftsim_scenario: 7\nname: x\n")
    write("scenario_loader", "anchors.yaml",
          "liftsim_scenario: 1\nname: &n a\nsimulation: {dt_s: 0.001, dt_s: 0.002}\n"
          "vessels: [*n, {id: 'x y'}]\ncranes: !!map {}\n")

    # wamit: first byte picks the reader (0 .1, 1 .3, 2 .4, 3 .hst, 4 .frc, 5 .frc forced, 6 .ss).
    def wamit(reader, text):
        return bytes([reader]) + text.encode()

    with open(os.path.join(HYDRO, "iti_barge", "barge.1")) as f:
        lines = f.read().splitlines(keepends=True)
    periods, keep = [], []
    for line in lines:
        per = float(line.split()[0])
        if per > 0 and per not in periods:
            periods.append(per)
        if per <= 0 or len(periods) <= 2:
            keep.append(line)
    write("wamit", "barge_1", wamit(0, "".join(keep)))
    with open(os.path.join(HYDRO, "iti_barge", "barge.3")) as f:
        lines = f.read().splitlines(keepends=True)
    periods, headings, keep = [], [], []
    for line in lines:
        per, beta = float(line.split()[0]), float(line.split()[1])
        if per not in periods:
            periods.append(per)
        if beta not in headings:
            headings.append(beta)
        if periods.index(per) < 2 and headings.index(beta) < 3:
            keep.append(line)
    write("wamit", "barge_3", wamit(1, "".join(keep)))
    write("wamit", "barge_4", wamit(2, "".join(keep)))
    with open(os.path.join(HYDRO, "iti_barge", "barge.hst")) as f:
        write("wamit", "barge_hst", wamit(3, f.read()))
    write("wamit", "frc_form1", wamit(4, "seed form 1\n1 0 1 0 0 0 0 0 0\n-1.0 VCG\n"
                                         "10 0 0\n0 12 0\n0 0 12\n0 NBETAH\n0 NFIELD\n"))
    rows = "".join(" ".join("1.0e6" if i == j else "0" for j in range(6)) + "\n" for i in range(6))
    write("wamit", "frc_form2", wamit(5, "seed form 2\n1 1 1 0 0 0 0 0 0\n1025.0 RHO\n0 0 -1\n1\n" +
                                      rows + "0\n0\n0 NBETAH\n0 NFIELD\n\x01"))
    write("wamit", "ss_two_states",
          wamit(6, "seed state space\n0 0 1 0 0 0\n2\n0 0 2 0 0 0\n-1.0 -2.0\n1.0 0.0\n"
                   "0 0 1 0 0 0\n0 0 0 0 0 0\n0 0\n0 0\n0.5 -0.25\n0 0\n0 0\n0 0\n"))
    write("wamit", "period_repeated", wamit(0, "  8.0  3  3  1.0  1.0\n  4.0  3  3  1.0  1.0\n"
                                               "  8.0  3  3  1.0  1.0\n"))

    # veres: first byte picks the reader (0 .re7, 1 .re1/.re8, 2 .hyd); the supply OSV's files
    # cut down to one speed, one heading and two frequencies.
    def cut_veres(name, counts_line, first_grid_line, block_lines):
        with open(os.path.join(HYDRO, "supply_osv", name)) as f:
            lines = f.read().splitlines(keepends=True)
        lines[counts_line - 1] = "     1     1     2     6\n"
        start = first_grid_line - 1
        return "".join(lines[:start] + lines[start:start + 2 + 2 * block_lines])

    # .re7: 9 header lines, version, counts, 6 mass rows; blocks of 1 + 36 + 1 lines (version 2).
    write("veres", "supply_re7", bytes([0]) + cut_veres("supply.re7", 11, 18, 38).encode())
    # .re1: 9 header lines, counts; blocks of 1 + 6 lines.
    write("veres", "supply_re1", bytes([1]) + cut_veres("supply.re1", 10, 11, 7).encode())
    with open(os.path.join(HYDRO, "supply_osv", "supply.hyd"), "rb") as f:
        write("veres", "supply_hyd", bytes([2]) + f.read())


if __name__ == "__main__":
    main()
