#define BOOST_TEST_MODULE vaup
#include <boost/test/unit_test.hpp>
