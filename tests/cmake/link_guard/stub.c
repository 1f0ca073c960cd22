int malt_link_guard_stub;
