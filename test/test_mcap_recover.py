# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Recovery of MCAP files whose writer died: at most one chunk lost, a valid indexed file."""

import os
import signal
import subprocess
import sys
import textwrap

import pytest

from conftest import REPO

# A writer that logs N messages, says so, then waits to be killed without closing the file.
_WRITER = textwrap.dedent('''
    import sys
    from sensor_msgs.msg import JointState
    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger
    log = McapLogger(sys.argv[1])
    log.attach('params.yaml', 'a: 1', media_type='application/yaml', log_time_ns=0)
    n = int(sys.argv[2])
    for i in range(n):
        log.write_ros('/mp3/joint_states',
                      JointState(name=['phi', 'delta'], position=[0.001 * i, 0.0]), 1000 * i)
    print('written', flush=True)
    sys.stdin.read()
''')


def _summary(path):
    from mcap.reader import make_reader

    with open(path, 'rb') as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        times = [m.log_time for _s, _c, m in reader.iter_messages(log_time_order=False)]
        return summary, times, list(reader.iter_attachments())


def _max_chunk_messages(path):
    """Return the largest number of messages in one chunk of ``path``."""
    summary, _t, _a = _summary(path)
    with open(path, 'rb') as fh:
        return max(_chunk_count(fh, c) for c in summary.chunk_indexes)


def _chunk_count(fh, cidx):
    from mcap.data_stream import ReadDataStream
    from mcap.records import Chunk
    from mcap.records import Message
    from mcap.stream_reader import breakup_chunk

    fh.seek(cidx.chunk_start_offset + 9)
    chunk = Chunk.read(ReadDataStream(fh))
    return sum(isinstance(r, Message) for r in breakup_chunk(chunk))


def test_killed_writer_loses_at_most_one_chunk(tmp_path):
    from mp3_analysis.recording.recover import recover

    src, out = tmp_path / 'killed.mcap', tmp_path / 'recovered.mcap'
    n = 5000
    env = dict(os.environ, PYTHONPATH=REPO)
    proc = subprocess.Popen([sys.executable, '-c', _WRITER, str(src), str(n)], env=env,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == 'written'
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    report = recover(src, out)
    summary, times, atts = _summary(out)
    assert summary.statistics.message_count == report.messages == len(times)
    assert times == [1000 * i for i in range(len(times))]
    per_chunk = _max_chunk_messages(out)
    assert n - per_chunk <= report.messages <= n
    assert [a.name for a in atts] == ['params.yaml']
    assert not report.had_footer


def _complete_file(path, n=4000):
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger

    with McapLogger(path) as log:
        for i in range(n):
            log.write_ros('/mp3/steering_torque', Float64(data=float(i)), 10 * i)
    return n


@pytest.mark.parametrize('cut', ['mid_last_chunk', 'mid_record_header', 'no_summary'])
def test_truncated_file(tmp_path, cut):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    from mp3_analysis.recording.recover import recover

    full, bad, out = tmp_path / 'full.mcap', tmp_path / 'bad.mcap', tmp_path / 'out.mcap'
    n = _complete_file(full)
    summary, _t, _a = _summary(full)
    chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
    last = chunks[-1]
    data = full.read_bytes()
    if cut == 'mid_last_chunk':
        end = last.chunk_start_offset + last.chunk_length // 2
    elif cut == 'mid_record_header':
        end = last.chunk_start_offset + 4
    else:   # everything up to the summary: all chunks and message indexes, no footer
        end = last.chunk_start_offset + last.chunk_length + last.message_index_length
    bad.write_bytes(data[:end])
    report = recover(bad, out)
    with open(full, 'rb') as fh:
        in_last = _chunk_count(fh, last)
    expected = n if cut == 'no_summary' else n - in_last
    assert report.messages == expected
    assert report.lost_anything == (cut != 'no_summary')
    assert report.dropped_chunks == (1 if cut == 'mid_last_chunk' else 0)
    with open(out, 'rb') as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        vals = [m.data for _s, _c, _m, m in reader.iter_decoded_messages()]
        assert reader.get_summary().statistics.message_count == expected
    assert vals == [float(i) for i in range(expected)]


def test_complete_file_is_rewritten_unchanged(tmp_path):
    from mp3_analysis.recording.recover import recover

    n = _complete_file(tmp_path / 'a.mcap', 100)
    report = recover(tmp_path / 'a.mcap', tmp_path / 'b.mcap')
    assert report.messages == n and report.had_footer and not report.lost_anything
    assert 'the input was complete' in report.summary()


def _cli(*args):
    return subprocess.run([sys.executable, '-m', 'mp3_analysis', 'mcap-recover', *args],
                          capture_output=True, text=True, cwd=REPO, timeout=120)


def test_cli_reports_and_refuses_bad_input(tmp_path):
    _complete_file(tmp_path / 'a.mcap', 200)
    data = (tmp_path / 'a.mcap').read_bytes()
    (tmp_path / 'cut.mcap').write_bytes(data[:len(data) // 2])
    res = _cli(str(tmp_path / 'cut.mcap'), str(tmp_path / 'out.mcap'))
    assert res.returncode == 0, res.stderr
    assert 'recovered' in res.stderr and 'dropped' in res.stderr
    (tmp_path / 'text.mcap').write_text('hello, not an mcap file\n')
    for bad in ('missing.mcap', 'text.mcap'):
        res = _cli(str(tmp_path / bad), str(tmp_path / 'o.mcap'))
        assert res.returncode == 2
        assert 'Traceback' not in res.stderr
        assert len(res.stderr.strip().splitlines()) == 1
        assert bad in res.stderr
