# The mission report: HTML rendering, well-formedness, and a real headless browser.
pdbt_test(pdbt_report_tests SOURCES report_html_test.cpp report_browser_test.cpp
          DEPS pdbt_cli_objects tinyxml2::tinyxml2)
