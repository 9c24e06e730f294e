from cocarry.web import SessionToken


def test_random_tokens_differ_and_match_themselves():
    a, b = SessionToken(), SessionToken()
    assert a.value != b.value
    assert len(a.value) >= 32
    assert a.matches(a.value)
    assert not a.matches(b.value)


def test_non_strings_and_near_misses_do_not_match():
    token = SessionToken("secret")
    for candidate in (None, 0, b"secret", "", "secre", "secret ", "SECRET"):
        assert not token.matches(candidate)


def test_repr_hides_the_value():
    assert "secret" not in repr(SessionToken("secret"))
