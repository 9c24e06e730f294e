import pytest

from cocarry.devices import Button, ButtonMapping, GamepadMapping, KeyboardMapping
from cocarry.errors import InvalidParameter


def test_defaults_are_valid_and_complete():
    for mapping in (GamepadMapping(), KeyboardMapping()):
        assert set(mapping.buttons().values()) == set(Button)


def test_keyboard_single_characters_ignore_case():
    mapping = KeyboardMapping()
    assert mapping.button_of("W") is Button.UP
    assert mapping.button_of("ArrowUp") is Button.UP
    assert mapping.button_of("arrowup") is None
    assert mapping.button_of("x") is None


def test_updated_replaces_only_listed_buttons():
    mapping = GamepadMapping().updated({"leadership": ["BTN_SELECT"]})
    assert mapping.leadership == ("BTN_SELECT",)
    assert mapping.up == GamepadMapping().up


def test_toml_file_is_loaded_from_a_table(tmp_path):
    path = tmp_path / "pad.toml"
    path.write_text('[devices.gamepad]\nleadership = ["BTN_MODE"]\nside_left = ["BTN_WEST"]\n')
    mapping = GamepadMapping.from_toml(path, "devices.gamepad")
    assert mapping.button_of("BTN_MODE") is Button.LEADERSHIP
    assert mapping.side_left == ("BTN_WEST",)
    assert GamepadMapping.from_toml(path, "devices.other") == GamepadMapping()


@pytest.mark.parametrize(
    ("toml", "key", "fragment"),
    [
        ('[pad]\njump = ["BTN_A"]\n', "pad.jump", "keys:"),
        ('[pad]\nup = "BTN_A"\n', "pad.up", "an array"),
        ("[pad]\nup = [3]\n", "pad.up[0]", "a string"),
        ('[pad]\nup = ["BTN_NOPE"]\n', "pad.up[0]", "evdev"),
        ('[pad]\nup = ["ABS_HAT0Y"]\n', "pad.up[0]", "axis half"),
        ('[pad]\nup = [""]\n', "pad.up[0]", "non-empty"),
        ('[pad]\nleadership = ["BTN_TL"]\n', "pad.leadership[0]", "already mapped"),
        ('[pad]\nleadership = ["BTN_A", "BTN_SOUTH"]\n', "pad.leadership[1]", "same code"),
        ("[pad\n", "pad", "valid TOML"),
        ("pad = 3\n", "pad", "a table"),
    ],
)
def test_invalid_gamepad_mapping_names_file_and_key(tmp_path, toml, key, fragment):
    path = tmp_path / "bad.toml"
    path.write_text(toml)
    with pytest.raises(InvalidParameter) as info:
        GamepadMapping.from_toml(path, "pad")
    assert info.value.key == key
    assert info.value.source == str(path)
    assert fragment in str(info.value)


def test_keyboard_duplicate_differing_only_in_case_is_rejected():
    with pytest.raises(InvalidParameter, match="already mapped"):
        KeyboardMapping(leadership=("W",))


def test_base_mapping_accepts_anything_but_duplicates():
    mapping = ButtonMapping(up=("foo",), down=("bar",))
    assert mapping.button_of("foo") is Button.UP
    with pytest.raises(InvalidParameter):
        ButtonMapping(up=("foo",), down=("foo",))
