"""The ``adrrt route`` and ``adrrt nets`` commands, run as a user would (a real subprocess)."""

from __future__ import annotations

import json

import pytest

from adrrt_sumo.network.catalog import network_index
from helpers import adrrt




def test_nets_lists_every_indexed_network_and_files_exist():
    out = adrrt("nets")
    assert out.returncode == 0
    for name, entry in network_index().items():
        assert name in out.stdout
        assert entry.path.is_file(), entry.path
    assert {"grid", "arterial", "spider", "random", "drt"} <= set(network_index())


def test_route_plain_output():
    out = adrrt("route", "--net", "grid", "--from", "A0A1", "--to", "D3D4")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert any("right" in line and "junction A3" in line for line in lines)
    assert any("left" in line and "junction D3" in line for line in lines)
    assert any("lane change left" in line for line in lines)
    assert lines[-1].startswith("length ") and "free-flow time" in lines[-1]


def test_route_json_and_plot(tmp_path):
    png = tmp_path / "route.png"
    out = adrrt("route", "--net", "drt", "--from", "142575690#8", "--to", "24214694#4", "--json", "--plot", str(png))
    if out.returncode != 0:
        pytest.fail(out.stderr)
    data = json.loads(out.stdout)
    assert {"edges", "lanes", "turns", "lane_changes", "length_m", "time_s"} <= set(data)
    assert data["edges"][0] == "142575690#8" and data["edges"][-1] == "24214694#4"
    for turn in data["turns"]:
        assert {"junction", "dir", "kind", "at_m"} <= set(turn)
    assert data["length_m"] > 0 and data["time_s"] > 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_route_by_position(tmp_path):
    out = adrrt("route", "--net", "grid", "--from", "206,300", "--to", "800,900", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["from"]["snap_distance_m"] < 5 and data["from"]["pos_m"] > 0


@pytest.fixture
def not_a_net(tmp_path):
    text = tmp_path / "notes.net.xml"
    text.write_text("this is not xml at all\n")
    routes = tmp_path / "routes.net.xml"
    routes.write_text("<routes/>\n")
    return text, routes


def bad(args, culprit):
    out = adrrt(*args)
    assert out.returncode == 2, (args, out.stdout, out.stderr)
    assert "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert culprit in lines[0], lines[0]
    assert out.stdout == ""


def test_bad_input_one_line_exit_2(tmp_path, not_a_net):
    text, routes = not_a_net
    bad(["route", "--net", str(tmp_path / "missing.net.xml"), "--from", "a", "--to", "b"], "missing.net.xml")
    bad(["route", "--net", "atlantis", "--from", "a", "--to", "b"], "atlantis")
    bad(["route", "--net", str(text), "--from", "a", "--to", "b"], "notes.net.xml")
    bad(["route", "--net", str(routes), "--from", "a", "--to", "b"], "routes.net.xml")
    bad(["route", "--from", "nope", "--to", "D3D4"], "'nope'")
    bad(["route", "--from", "A0A1", "--to", "A0A1_9"], "'A0A1_9'")
    bad(["route", "--from", "9000,9000", "--to", "D3D4"], "(9000, 9000)")
    bad(["route", "--net", "arterial", "--from", "J1_W", "--to", "J2_E"], "'J1_W' to 'J2_E'")
    bad(["route", "--net", "drt", "--vclass", "ship", "--from", "142575690#8", "--to", "24214694#4"], "'ship'")
    bad(["route", "--vclass", "zeppelin", "--from", "A0A1", "--to", "D3D4"], "'zeppelin'")
    bad(["route", "--lane-change-penalty", "-1", "--from", "A0A1", "--to", "D3D4"], "-1")


def test_a_u_turn_left_out_is_said_and_the_penalty_takes_it():
    out = adrrt("route", "--net", "grid", "--from", "B1B2.160.00", "--to", "B2B1")
    assert out.returncode == 0, out.stderr
    assert "adrrt: note: this route avoids a U-turn at junction B2" in out.stderr
    taken = adrrt("route", "--net", "grid", "--from", "B1B2.160.00", "--to", "B2B1", "--u-turn-penalty", "50")
    assert taken.returncode == 0 and "u-turn" in taken.stdout and "note" not in taken.stderr
    only = adrrt("route", "--net", "arterial", "--from", "J1_W", "--to", "J2_E")
    assert only.returncode == 2 and "Traceback" not in only.stderr
    assert "the only routes take a U-turn at junction W (J1_W -> W_J1" in only.stderr
    bad = adrrt("route", "--net", "grid", "--from", "B1B2.160.00", "--to", "B2B1", "--u-turn-penalty", "-3")
    assert bad.returncode == 2 and "--u-turn-penalty must be a finite number >= 0, got -3" in bad.stderr
