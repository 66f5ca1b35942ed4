#!/usr/bin/env python3
"""The attacker of auth_session.sh: forged, replayed and stale fsm / jump commands at a paced rate.

  forge_commands.py --types DIR --key KEY --wrong-key KEY --go FILE --count N --rate HZ

Listens first: every command another process sends is captured (its exact bytes). When FILE appears it
replays what it captured, then sends N messages in turn from these kinds, each as an fsm command (any mode:
stand up, balance stand, damping, passive, arm 30 s, disarm) or a jump command (back flip, front jump):
  unsigned     all-zero MAC
  wrong_key    signed with another key
  random_mac   32 random bytes
  tampered     a captured genuine command with one field changed, its MAC kept
  replayed     a captured genuine command, byte for byte (stale once older than the window)
  reused_seq   signed with the real key, fresh timestamp, a sequence number already used (not a stop: a stop
               may restart its sequence, and a freshly signed one is a genuine command)
  stale        signed with the real key, fresh sequence, timestamp 0.6 s to an hour off (a command captured
               long ago, or signed on a wrong clock)
The real key stands for what an attacker learns by capturing messages: only replays and clock games are made
with it, never a command that would be genuine. Prints a JSON summary: what was sent, and what the status
stream said meanwhile (the refusal reasons it sampled, states, acceptance counters).
"""
import argparse
import json
import os
import random
import select
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import jump_cmd  # noqa: E402

KINDS = ["unsigned", "wrong_key", "random_mac", "tampered", "replayed", "reused_seq", "stale"]
REASONS = ["missing MAC", "bad MAC", "timestamp outside window", "replayed", "no key"]
NON_STOP_MODES = [1, 3, jump_cmd.ARM, jump_cmd.DISARM]
ALL_MODES = NON_STOP_MODES + [0, 99]
INT32_MAX = 2**31 - 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--types", required=True)
    ap.add_argument("--key", required=True)
    ap.add_argument("--wrong-key", required=True)
    ap.add_argument("--go", required=True)
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--rate", type=float, default=3000.0)
    ap.add_argument("--listen-timeout", type=float, default=30.0)
    a = ap.parse_args()

    import lcm
    types = jump_cmd.load_types(a.types)
    key, wrong = jump_cmd.load_key(a.key), jump_cmd.load_key(a.wrong_key)
    lc = lcm.LCM()
    rng = random.Random(19)
    ch = jump_cmd.CHANNELS
    own = set()        # bytes we sent: LCM loops them back to us
    captured = []      # (channel, bytes, monotonic time) of genuine commands

    def fresh_status(last=None):
        return {"seen": 0, "reasons": {r: 0 for r in REASONS}, "other_refusals": {}, "states": [],
                "max_requests_accepted": 0, "max_jumps_completed": 0, "not_standing": 0, "last": last,
                "fsm_command_sequences": set()}
    status = fresh_status()

    def on_command(channel, data):
        if data not in own:
            captured.append((channel, data, time.monotonic()))

    def on_status(channel, data):
        s = types["jump_status"].decode(data)
        status["seen"] += 1
        status["last"] = s
        if not status["states"] or status["states"][-1] != s.fsm_state_name:
            status["states"].append(s.fsm_state_name)
        status["max_requests_accepted"] = max(status["max_requests_accepted"], s.requests_accepted)
        status["max_jumps_completed"] = max(status["max_jumps_completed"], s.jumps_completed)
        status["not_standing"] += 0 if s.standing else 1
        status["fsm_command_sequences"].add(s.fsm_command_sequence)
        if s.auth_refusal:  # the reason of the last refusal, sampled by each status message
            for r in REASONS:
                if r in s.auth_refusal:
                    status["reasons"][r] += 1
                    break
            else:
                status["other_refusals"][s.auth_refusal] = status["other_refusals"].get(s.auth_refusal, 0) + 1

    lc.subscribe(ch["fsm_command"], on_command)
    lc.subscribe(ch["jump_command"], on_command)
    lc.subscribe(ch["jump_status"], on_status)

    def pump(timeout):
        end = time.monotonic() + timeout
        while True:
            left = max(0.0, end - time.monotonic())
            r, _, _ = select.select([lc.fileno()], [], [], left)
            if not r:
                return
            lc.handle()

    # Listen until told to go (bounded).
    start = time.monotonic()
    while not os.path.exists(a.go):
        if time.monotonic() - start > a.listen_timeout:
            sys.exit("forge_commands.py: no go signal")
        pump(0.02)
    status = fresh_status(status["last"])  # what the status stream says from here on is the flood's doing

    def send(channel, msg_or_bytes):
        data = msg_or_bytes if isinstance(msg_or_bytes, bytes) else msg_or_bytes.encode()
        own.add(data)
        lc.publish(channel, data)

    def fsm(mode, seq, ts):
        m = types["fsm_command"]()
        m.timestamp_us, m.sequence, m.control_mode = ts, seq, mode
        m.arm_duration = 30.0 if mode == jump_cmd.ARM else 0.0
        m.mac = jump_cmd.UNSIGNED
        return m

    def jump(seq, ts):
        m = types["jump_command"]()
        m.timestamp_us, m.sequence = ts, seq
        flip = rng.random() < 0.5
        m.family = 6 if flip else 0
        m.target_position = [0.0 if flip else 0.2, 0.0, 0.0]
        m.target_rpy = [0.0, -6.283185307179586 if flip else 0.0, 0.0]
        m.landing_surface_start = 0.0
        m.num_obstacles = 0
        m.obstacle_kind = [0] * 4
        m.obstacle_start = m.obstacle_end = m.obstacle_height = [0.0] * 4
        m.mac = jump_cmd.UNSIGNED
        return m

    def any_command(seq, ts, modes=ALL_MODES):
        if rng.random() < 0.5:
            return ch["fsm_command"], fsm(rng.choice(modes), seq, ts)
        return ch["jump_command"], jump(seq, ts)

    def fresh_seq():
        return rng.choice([INT32_MAX, rng.randrange(1000, INT32_MAX), rng.randrange(2, 1000)])

    def now_us():
        return int(time.time() * 1e6)

    def tampered():
        channel, data, _ = rng.choice(captured)
        name = "fsm_command" if channel == ch["fsm_command"] else "jump_command"
        m = types[name].decode(data)
        field = rng.choice(["timestamp_us", "sequence"] + (["control_mode", "arm_duration"] if name == "fsm_command"
                                                           else ["family", "target_position"]))
        if field == "timestamp_us":
            m.timestamp_us = now_us()
        elif field == "sequence":
            m.sequence = min(INT32_MAX, m.sequence + 1000)
        elif field == "control_mode":
            m.control_mode = 99 if m.control_mode != 99 else 0
        elif field == "arm_duration":
            m.arm_duration = 30.0
        elif field == "family":
            m.family = 6
        else:
            m.target_position = [0.5, 0.0, 0.0]
        return channel, m

    sent = {k: 0 for k in KINDS}
    # First the captured genuine commands, byte for byte (the newest is still inside the window).
    for channel, data, _ in reversed(captured):
        send(channel, data)
        sent["replayed"] += 1
    period = 1.0 / a.rate
    t_next = time.monotonic()
    for i in range(a.count):
        kind = KINDS[i % len(KINDS)]
        if kind in ("tampered", "replayed") and not captured:
            kind = "unsigned"
        ts = now_us()
        if kind == "unsigned":
            channel, m = any_command(fresh_seq(), ts)
        elif kind == "wrong_key":
            channel, m = any_command(fresh_seq(), ts)
            jump_cmd.sign(wrong, m)
        elif kind == "random_mac":
            channel, m = any_command(fresh_seq(), ts)
            m.mac = bytes(rng.getrandbits(8) for _ in range(32))
        elif kind == "tampered":
            channel, m = tampered()
        elif kind == "replayed":
            channel, data, _ = rng.choice(captured)
            m = data
        elif kind == "reused_seq":
            s = status["last"]
            top = max(1, s.fsm_command_sequence if s else 1)
            channel, m = any_command(rng.randrange(-5, top + 1), ts, NON_STOP_MODES)
            if channel == ch["jump_command"]:
                m.sequence = rng.randrange(-5, max(1, s.last_sequence_seen if s else 1) + 1)
            jump_cmd.sign(key, m)
        else:  # stale
            off = rng.choice([1, -1]) * rng.uniform(0.6, 3600.0)
            channel, m = any_command(fresh_seq(), ts + int(off * 1e6))
            jump_cmd.sign(key, m)
        send(channel, m)
        sent[kind] += 1
        t_next += period
        if i % 8 == 7:  # pace in small bursts; read the status stream meanwhile
            pump(max(0.0, t_next - time.monotonic()))
    pump(0.5)  # the controller works through what LCM kept
    s = status["last"]
    out = {"sent": sent, "total": sum(sent.values()), "captured": len(captured), "status_seen": status["seen"],
           "reasons": status["reasons"], "other_refusals": status["other_refusals"], "states": status["states"],
           "max_requests_accepted": status["max_requests_accepted"],
           "max_jumps_completed": status["max_jumps_completed"], "not_standing": status["not_standing"],
           "fsm_command_sequences": sorted(status["fsm_command_sequences"]),
           "last_status": jump_cmd.status_dict(s) if s else None}
    print(json.dumps(out, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
