"""The line-keeping YAML loader, the error type and the emitter."""

from __future__ import annotations

import codecs
import math
import pickle
import tracemalloc

import pytest
import yaml

from coroute.io import MissionFileError, decode_text, load_yaml, read_text, yamlsource
from coroute.io import text as text_module
from coroute.io.emit import dump, scalar
from coroute.io.errors import shown
from coroute.io.yamlsource import MissionLoader


def test_lines_of_nested_key_paths():
    doc = load_yaml("a: 1\nuav: {speed_mps: 2}\nnodes:\n  - {id: A, x: 2}\n  - [p, q]\n", "s.yaml")
    assert doc.value == {"a": 1, "uav": {"speed_mps": 2}, "nodes": [{"id": "A", "x": 2}, ["p", "q"]]}
    assert doc.line("uav.speed_mps") == 2
    assert doc.line("nodes") == 3
    assert doc.line("nodes[0].x") == 4
    assert doc.line("nodes[1][1]") == 5
    assert doc.line("nodes[1].missing") == 5  # falls back to the nearest ancestor
    assert doc.line("nowhere") == 1


def test_inf_and_exponent_floats():
    doc = load_yaml("a: .inf\nb: 1e-5\nc: 2.5e5\nd: -1E+3\ne: '1e5'\nf: 7\n")
    assert doc.value["a"] == math.inf
    assert doc.value["b"] == 1e-5 and doc.value["c"] == 2.5e5 and doc.value["d"] == -1000.0
    assert doc.value["e"] == "1e5"  # quoted stays a string
    assert doc.value["f"] == 7 and isinstance(doc.value["f"], int)


def test_safe_semantics_reject_python_tags():
    with pytest.raises(MissionFileError):
        load_yaml("a: !!python/object:os.system x\n")


def test_syntax_error_has_line_and_start_of_construct():
    with pytest.raises(MissionFileError) as info:
        load_yaml("a: 1\nb: {c: 1\nd: 2\n", "bad.yaml")
    err = info.value
    assert err.path == "bad.yaml" and err.line == 3
    assert "invalid YAML" in str(err) and "line 2" in str(err)


def test_duplicate_and_non_string_keys():
    with pytest.raises(MissionFileError, match=r"x.yaml:3: a: duplicate key 'a' \(first at line 1\)"):
        load_yaml("a: 1\nb: 2\na: 3\n", "x.yaml")
    with pytest.raises(MissionFileError, match="keys must be strings"):
        load_yaml("a: {1: x}\n", "x.yaml")


def test_merge_keys_resolve_like_safe_loader():
    text = "base: &b {speed_mps: 3}\nuav:\n  <<: *b\n  power_w: 5\n"
    assert load_yaml(text).value == yaml.safe_load(text)


def test_error_string_and_pickle():
    err = MissionFileError("state.yaml", "uav.speed_mps", 12, "must be a positive finite number (got -3.0)")
    assert str(err) == "state.yaml:12: uav.speed_mps: must be a positive finite number (got -3.0)"
    assert isinstance(err, ValueError)
    assert str(MissionFileError("s.yaml", "", None, "empty")) == "s.yaml: empty"
    back = pickle.loads(pickle.dumps(err))
    assert (back.path, back.key, back.line, back.reason) == (err.path, err.key, err.line, err.reason)


@pytest.mark.parametrize("value", [0.1 + 0.2, 1e-5, 1e20, -2.5e-300, 5e-324, 1.7976931348623157e308, 3.0, -0.0,
                                   math.inf, -math.inf, 0, 12, True, None, "A0", "7", "yes", "null", "1e5",
                                   "a b", "x: y", "-", "", "ünï", "'q'", '"dq"', "#c", "[x]", "\x00", "a\x1bb",
                                   "\x7f", "\x85", "é\x9f", "a\u2028b", "\u2029", "\ud800", "😀\x01", 'b\\"q', "\t\n"])
def test_scalars_read_back_exactly(value):
    text = scalar(value)
    back = yaml.load(f"v: {text}\n", Loader=MissionLoader)["v"]
    assert back == value and type(back) is type(value)
    if isinstance(value, float) and math.isfinite(value):
        assert math.copysign(1, back) == math.copysign(1, value)
        assert yaml.safe_load(f"v: {text}\n")["v"] == value  # any YAML 1.1 reader agrees


def test_dump_layout():
    text = dump({"k": 1, "m": {"a": 1, "b": [1, 2]}, "n": {"u": {"x": 1}}, "items": [{"a": 1}, [1, 2]], "e": []})
    assert text == "k: 1\nm: {a: 1, b: [1, 2]}\nn:\n  u: {x: 1}\nitems:\n  - {a: 1}\n  - [1, 2]\ne: []\n"


def test_libyaml_and_pure_python_parsers_agree(monkeypatch):
    from iotiny import DATA

    from coroute.io import yamlsource

    texts = [p.read_text() for p in sorted(DATA.glob("*.yaml"))] + ["a: 1e5\nb: [.inf, -.inf, 0x1F, 0o7, ~]\n"]
    fast = [load_yaml(t) for t in texts]
    monkeypatch.setattr(yamlsource, "_FastLoader", yamlsource.MissionLoader)
    pure = [load_yaml(t) for t in texts]
    assert [(d.value, d.lines) for d in fast] == [(d.value, d.lines) for d in pure]


# ---------------------------------------------------------------------- hostile and broken text
@pytest.mark.parametrize("text, fragments", [
    ("a: !!float abc\n", ["a: invalid value 'abc' for the tag !!float"]),
    ("a: !!int 1.5\n", ["a: invalid value '1.5' for the tag !!int"]),
    ("a: !!int\n", ["a: invalid value '' for the tag !!int"]),
    ("a: !!timestamp 2020-99-99\n", ["a: invalid value '2020-99-99' for the tag !!timestamp"]),
    ("a: !!bool maybe\n", ["a: invalid value 'maybe' for the tag !!bool"]),
    ("a: !!timestamp 2020-13-01\n", ["a: invalid value '2020-13-01' for the tag !!timestamp", "month"]),
    ("a: !!binary 'a'\n", ["a: invalid value 'a' for the tag !!binary"]),
    ("a: !custom x\n", ["a: invalid value 'x' for the tag !custom"]),
    ("a: !!seq x\n", ["a: invalid value 'x' for the tag !!seq"]),
    ("a:\n  !!float b: 1\n", [":2: a: invalid value 'b' for the tag !!float"]),
    ("a: !!set {x, y}\n", ["a: unsupported tag !!set on a mapping"]),
    ("a: !!omap [x: 1]\n", ["a: unsupported tag !!omap on a list"]),
    ("a: &x [1, *x]\n", ["a[1]: recursive alias *x"]),
    ("a: &x {b: {c: *x}}\n", ["a.b.c: recursive alias *x"]),
    ("a: *nowhere\n", ["a: invalid YAML: undefined alias *nowhere"]),
    ("a: 1\n---\nb: 2\n", [":2: yaml: invalid YAML: expected a single document"]),
    ("a:\n  ? [x]\n  : 1\n", [":2: a: mapping keys must be strings (got a list)"]),
    ("a: {1: x}\n", ["a: mapping keys must be strings (got '1')"]),
    ("<<: 5\n", ["<<: a '<<' merge key takes a mapping or a list of mappings"]),
    ("a: b\x01c\n", [":1: yaml: invalid YAML: character U+0001 at column 5"]),
    ("a: 1\nb: 'x\x00y'\n", [":2: yaml: invalid YAML: character U+0000 at column 6", "binary or UTF-16"]),
    ("a: \x85\x9f\n", ["character U+009F at column 5"]),
])
def test_bad_text_is_a_located_one_line_error(text, fragments):
    with pytest.raises(MissionFileError) as info:
        load_yaml(text, "f.yaml")
    message = str(info.value)
    assert message.startswith("f.yaml") and "\n" not in message
    for fragment in fragments:
        assert fragment in message, message


@pytest.mark.parametrize("text", [
    "a: " + "[" * 101 + "]" * 101 + "\n",
    "a: " + "[" * 5000 + "]" * 5000 + "\n",  # past libyaml's own limit (1000)
    "a: " + "{b: " * 150 + "1" + "}" * 150 + "\n",
    "".join(" " * i + "k:\n" for i in range(150)) + " " * 150 + "v\n",  # block style
])
def test_nesting_is_capped(text):
    with pytest.raises(MissionFileError, match=f"nested deeper than {yamlsource.MAX_DEPTH} levels"):
        load_yaml(text)


def test_nesting_up_to_the_cap_reads():
    depth = yamlsource.MAX_DEPTH - 1  # the top-level mapping is one level
    doc = load_yaml("a: " + "[" * depth + "]" * depth + "\n")
    value = doc.value["a"]
    for _ in range(depth - 1):
        value = value[0]
    assert value == []


def alias_bomb(levels: int, width: int = 10) -> str:
    """The "billion laughs": level k is ``width`` aliases of level k - 1."""
    lines = ["a0: &a0 [" + ", ".join(["lol"] * width) + "]"]
    for k in range(1, levels):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def test_an_alias_bomb_is_refused_before_it_is_built():
    tracemalloc.start()
    try:
        with pytest.raises(MissionFileError, match="aliases expand to more than"):
            load_yaml(alias_bomb(12))  # 10**12 values if expanded
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 20 * 2**20  # bytes: nothing was expanded


def test_aliases_share_the_anchor_value_and_point_at_their_own_line():
    doc = load_yaml("base: &b {x: 1, y: [2, 3]}\nfirst: *b\nsecond:\n  - *b\n", "s.yaml")
    assert doc.value["first"] is doc.value["base"] is doc.value["second"][0]
    assert doc.line("first.y[1]") == 2 and doc.line("second[0].x") == 4
    assert load_yaml(alias_bomb(5)).value["a4"][9][9][9][9] == ["lol"] * 10  # small ones still read


@pytest.mark.parametrize("text", [
    "base: &b {a: 1, b: 2}\nm: {<<: *b, b: 3}\n",  # the mapping's own key wins
    "m: {b: 3, <<: {a: 1, b: 2}}\n",
    "x: &x {a: 1}\ny: &y {a: 2, c: 3}\nm: {<<: [*x, *y]}\n",  # the first of a list wins
    "x: &x {a: 1}\ny: &y {a: 2}\nm:\n  <<: *x\n  <<: *y\n",  # a later '<<' wins
    "m: {'<<': 1}\n",  # a quoted '<<' is a key
])
def test_merge_keys_resolve_like_safe_loader_with_overrides(text):
    assert load_yaml(text).value == yaml.safe_load(text)


def test_huge_integers_read_and_hex_ones_are_shown_short():
    assert load_yaml("a: " + "9" * 400 + "\n").value["a"] == int("9" * 400)
    value = load_yaml("a: 0x" + "f" * 5000 + "\n").value["a"]
    assert value.bit_length() == 20000
    assert shown(value) == "<an integer of 20000 bits>"


def test_shown_cuts_long_and_nested_values():
    assert len(shown("x" * 10**6)) < 80
    assert len(shown([[1] * 1000] * 1000)) < 100
    assert shown("a\nb") == "'a\\nb'"


@pytest.mark.parametrize("data, line, fragment", [
    (codecs.BOM_UTF16_LE + "coroute: 1\n".encode("utf-16-le"), 1, "is UTF-16 text"),
    (codecs.BOM_UTF32_BE + "coroute: 1\n".encode("utf-32-be"), 1, "is UTF-32 text"),
    (b"coroute: 1\nmission: {name: caf\xe9}\n", 2, "byte 0xe9 at column 20"),
    (b"a: 1\nb: \xc3\xa9\xff\n", 2, "byte 0xff at column 5"),
    (bytes(range(256)) * 4, None, "is a binary file"),
])
def test_text_that_is_not_utf8_is_named(data, line, fragment):
    with pytest.raises(MissionFileError) as info:
        decode_text(data, "f.yaml")
    assert info.value.line == line and fragment in str(info.value)


def test_a_utf8_byte_order_mark_is_dropped():
    assert decode_text(codecs.BOM_UTF8 + "a: é\n".encode()) == "a: é\n"


def test_read_text_refuses_a_file_over_the_limit_without_reading_it_all(tmp_path, monkeypatch):
    monkeypatch.setattr(text_module, "MAX_DOCUMENT_CHARS", 1000)
    monkeypatch.setattr(yamlsource, "MAX_DOCUMENT_CHARS", 1000)
    path = tmp_path / "big.yaml"
    path.write_text("a: 1\n" * 1000)
    with pytest.raises(MissionFileError, match="is larger than"):
        read_text(path)
    with pytest.raises(MissionFileError, match="is longer than"):
        load_yaml("a: 1\n" * 1000)
    small = tmp_path / "small.yaml"
    small.write_text("a: 1\n")
    assert read_text(small) == "a: 1\n"


def test_a_syntax_error_in_a_long_document_is_reported_by_libyaml_directly(monkeypatch):
    if yamlsource._FastLoader is yamlsource.MissionLoader:
        pytest.skip("PyYAML without libyaml")
    text = "items:\n" + "  - {a: 1}\n" * 20000 + "  - {a: 1\n"
    assert len(text) > yamlsource._REPARSE_CHARS
    pure = []
    monkeypatch.setattr(yamlsource, "MissionLoader", lambda text: pure.append(1))  # must not be used
    with pytest.raises(MissionFileError) as info:
        load_yaml(text, "long.yaml")
    assert info.value.line == 20003 and "invalid YAML" in str(info.value) and not pure
